#!/usr/bin/env bash
# Whole-run benchmark: runs `capsph run` on the dam break and the two capillary tubes over short
# spans, on 1 and 2 threads, and writes their particle-steps/s (from each run's run.toml, set-up
# and output included) as JSON in the shape of Google Benchmark's output, for bench/bench_table.py.
#
#   bench/run_cases.sh [--smoke] [--repeat R] [--threads "1 2"] [OUT.json]
#
# OUT.json defaults to bench_run_cases.json. CAPSPH names the program (default build/capsph, from
# the repository root). --smoke: 20 steps of each case on 1 thread (a few seconds), for ctest.
# Runs are pinned with OMP_PROC_BIND=close OMP_PLACES=cores; the output directories are removed.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
capsph=${CAPSPH:-$root/build/capsph}
smoke=0 repeat=1 threads="1 2" out=bench_run_cases.json
while [ $# -gt 0 ]; do
  case "$1" in
    --smoke) smoke=1 threads=1 ;;
    --repeat) repeat=$2; shift ;;
    --threads) threads=$2; shift ;;
    -h|--help) sed -n '2,9p' "${BASH_SOURCE[0]}"; exit 0 ;;
    -*) echo "run_cases.sh: unknown option $1" >&2; exit 2 ;;
    *) out=$1 ;;
  esac
  shift
done
[ -x "$capsph" ] || { echo "run_cases.sh: no capsph program at $capsph (set CAPSPH)" >&2; exit 2; }

# case name, scene file, span override (the simulated time; about 1000 steps each), then any
# further overrides: dam_break_morris is the LAMMPS comparison's configuration (Morris viscosity, water's mu,
# no artificial viscosity), as in bench_step's dam_break_step/morris.
morris="physics.artificial_viscosity.alpha=0 physics.laminar_viscosity=true"
morris+=" material.water.viscosity=1e-3 material.wall.viscosity=1e-3"
cases=(
  "dam_break cases/dam_break.toml time.end=0.05"
  "dam_break_morris cases/dam_break.toml time.end=0.05 $morris"
  "tube_quick cases/tube_quick.toml time.end=2e-3"
  "tube_paper cases/tube_paper.toml time.end=5e-4"
)

scratch=$(mktemp -d "${TMPDIR:-/tmp}/capsph_run_cases.XXXXXX")
trap 'rm -rf "$scratch"' EXIT

# The value of `key = value` in the [summary] table of a run.toml.
summary_value() {
  sed -n '/^\[summary\]/,$p' "$1" | sed -n "s/^$2 = //p" | head -n 1
}

# One result in Google Benchmark's shape; kokkos_threads per entry, as one file holds both counts.
entry_format='{"name": "run_%s", "run_name": "run_%s", "run_type": "iteration", '
entry_format+='"repetition_index": %d, "kokkos_threads": "%s", "iterations": 1, '
entry_format+='"real_time": %s, "time_unit": "s", "particles": %s, "steps": %s, '
entry_format+='"particle-steps/s": %s, "span": "%s"}'
entries=()
for t in $threads; do
  for entry in "${cases[@]}"; do
    read -r name scene span extra <<<"$entry"
    [ "$smoke" = 1 ] && span=time.max_steps=20
    sets=(--set "$span")
    for s in ${extra:-}; do sets+=(--set "$s"); done
    for ((r = 0; r < repeat; ++r)); do
      dir=$scratch/${name}_t${t}_r$r
      (cd "$root" && OMP_NUM_THREADS=$t OMP_PROC_BIND=close OMP_PLACES=cores \
         "$capsph" run "$scene" --out "$dir" --threads "$t" --quiet "${sets[@]}" \
         >"$dir.log" 2>&1) || {
        echo "run_cases.sh: capsph run $scene failed:" >&2; cat "$dir.log" >&2; exit 1; }
      record=$dir/run.toml
      status=$(summary_value "$record" status)
      [ "$status" = '"completed"' ] || { echo "run_cases.sh: $name: $status" >&2; exit 1; }
      particles=$(summary_value "$record" particles)
      steps=$(summary_value "$record" steps)
      wall=$(summary_value "$record" wall_time)
      rate=$(summary_value "$record" particle_steps_per_second)
      echo "$name, $t thread(s): $particles particles, $steps steps, $wall s," \
           "$rate particle-steps/s" >&2
      entries+=("$(printf "    $entry_format" "$name" "$name" "$r" "$t" "$wall" "$particles" \
                   "$steps" "$rate" "$span")")
    done
  done
done

{
  printf '{\n  "context": {\n'
  printf '    "date": "%s",\n' "$(date -u +%Y-%m-%dT%H:%M:%SZ)"
  printf '    "host_name": "%s",\n' "$(hostname)"
  printf '    "capsph": "%s",\n' "$("$capsph" --version 2>/dev/null | head -n 1)"
  printf '    "program": "run_cases.sh"\n  },\n'
  printf '  "benchmarks": [\n'
  for ((k = 0; k < ${#entries[@]}; ++k)); do
    printf '%s%s\n' "${entries[k]}" "$([ $k -lt $((${#entries[@]} - 1)) ] && echo ,)"
  done
  printf '  ]\n}\n'
} >"$out"
echo "run_cases.sh: wrote $out" >&2
