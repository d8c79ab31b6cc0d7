#!/usr/bin/env bash
# The extremes suite (docs/extremes.md): capsph at the edges of its operating range.
# Every case either runs stably and its accuracy is checked against a known answer, or stops
# with exit code 3 and the right diagnosis; no case may write a NaN or an inf into any output
# file (series.csv, snapshots, checkpoint, run.toml). Prints one table (markdown) of what was
# set, what was expected and what happened, and writes it to OUT_DIR/extremes.md.
#
#   run_extremes.sh CAPSPH OUT_DIR
#
# Environment:
#   CAPSPH_EXTREMES_JOBS     2 (default): two lanes of cases side by side, each run on 1 thread
#                            (the tube cases in one, the rest in the other); 1: every
#                            case one after the other on CAPSPH_EXTREMES_THREADS threads.
#   CAPSPH_EXTREMES_THREADS  threads per run when JOBS = 1 (default 2). The single-particle and
#                            one-row cases always use 1: a step of 1-40 particles costs less than
#                            a parallel dispatch.
# Two one-thread lanes use 2 cores better than one two-thread run, and much better on a shared,
# loaded machine, where two spinning OpenMP threads ran 8-10x slower than one thread (measured;
# OMP_WAIT_POLICY defaults to passive here for the same reason). Results are bitwise identical
# for any thread count (docs/solver.md), so none of this changes them.
set -uo pipefail
capsph=$1
out=$2
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
jobs=${CAPSPH_EXTREMES_JOBS:-2}
if [ "$jobs" -ge 2 ]; then threads=1; else threads=${CAPSPH_EXTREMES_THREADS:-2}; fi
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
check=(/usr/bin/python3 "$here/check_extremes.py")
cases=$root/cases
ext=$here
rm -rf "$out"
mkdir -p "$out/rows"
suite_start=$(date +%s.%N)

# run_case NAME THREADS ARGS...: capsph run ARGS --out OUT/NAME; sets rc and seconds.
run_case() {
  local name=$1 nthreads=$2
  shift 2
  local t0 t1
  t0=$(date +%s.%N)
  "$capsph" run "$@" --out "$out/$name" --quiet --threads "$nthreads" \
    >"$out/$name.stdout" 2>"$out/$name.stderr"
  rc=$?
  t1=$(date +%s.%N)
  seconds=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }')
}

# verdict ORDER NAME WHAT EXPECTED EXPECTED_RC CHECK...: the exit code (EXPECTED_RC: a code or
# alternatives, "0|3"), then (one Python process) the NaN/Inf check of every output file and
# CHECK, a check_extremes.py subcommand with its arguments ("{rc}" stands for the exit code).
# Writes the table row to OUT/rows/ORDER.row (and ORDER.fail on failure).
verdict() {
  local order=$1 name=$2 what=$3 expected=$4 expected_rc=$5
  shift 5
  local actual ok=1 result
  if ! [[ "$rc" =~ ^($expected_rc)$ ]]; then
    ok=0
    actual="exit $rc (expected $expected_rc): $(cat "$out/$name.stdout" "$out/$name.stderr" | head -c 400 | tr '\n|' ' /')"
  else
    local args=("${@//\{rc\}/$rc}") extra=(+ finite "$out/$name")
    if [ "$1" = finite ] || [ "$1" = refused ]; then extra=(); fi
    result=$("${check[@]}" "${args[@]}" "${extra[@]}" 2>&1)
    [ $? -eq 0 ] || ok=0
    result=$(printf '%s\n' "$result" | grep -E '^(RESULT|FAIL)' | sed 's/^RESULT: //' |
             sed 's/ all finite$/ all finite (NaN\/Inf check)/' | tr '|' '/' | paste -sd '~' | sed 's/~/; /g')
    [ -n "$result" ] || { ok=0; result="the check printed nothing"; }
    actual="exit $rc; $result"
  fi
  local mark=PASS
  if [ $ok -eq 0 ]; then
    mark=FAIL
    echo "FAIL $name: $actual"
    echo "     output: $out/$name, $out/$name.stdout, $out/$name.stderr"
    touch "$out/rows/$order.fail"
  else
    echo "ok   $name (${seconds} s)"
  fi
  echo "| $name | $what | $expected | **$mark** $actual | $seconds s |" >"$out/rows/$order.row"
}

# ---- lane 1: the capillary tube with a moving substrate ------------------------------------------
lane_tube() {
  # Substrate speeds (cases/tube_quick.toml). One 2 ms relaxation at rest, then four branches
  # (capsph run --start-from) of 1 ms: the substrate ramps to V over 0.2 ms and moves at V for
  # 0.8 ms. The V = 0 branch is the control: it takes the line's own motion (the column still
  # oscillates after its climb up the walls) out of the others.
  run_case tube_relax "$threads" "$cases/tube_quick.toml" --set time.end=0.002 \
    --set output.snapshot_interval=5e-4
  verdict 11 tube_relax "tube_quick, 2 ms at rest (the branches start from it)" \
    "exit 0 (set-up of the substrate cases)" 0 finite "$out/tube_relax"
  local branch_set=(--start-from "$out/tube_relax" --set time.end=0.003 --set motion[0].start=0.002
                    --set motion[0].ramp=2e-4 --set output.snapshot_interval=1e-4)
  run_case substrate_0 "$threads" "$cases/tube_quick.toml" "${branch_set[@]}" \
    --set "motion[0].velocity=[0.0, 0.0]"
  verdict 12 substrate_0 "tube branch, substrate at rest (the control of the next three)" \
    "exit 0" 0 finite "$out/substrate_0"
  local order=13 spec name v linear expected
  for spec in "substrate_20mm_s:2e-2" "substrate_200mm_s:2e-1" "substrate_0.0002mm_s:2e-7"; do
    name=${spec%%:*} v=${spec#*:}
    run_case "$name" "$threads" "$cases/tube_quick.toml" "${branch_set[@]}" \
      --set "motion[0].velocity=[0.0, $v]"
    linear=()
    expected="exit 0, no warning; substrate displaced by v (t - t0 - ramp/2) to rounding; liquid centroid follows it (25 %); contact line = centroid + circular-meniscus change of the measured angle (10 %)"
    if [ "$v" = "2e-7" ]; then
      linear=("$out/substrate_20mm_s:2e-2")
      expected="$expected; response / v = the 20 mm/s run's (linear response, 0.05)"
    fi
    verdict $order "$name" "tube branch, substrate up at $v m/s (ramp 0.2 ms, then 0.8 ms at v)" \
      "$expected" 0 substrate "$out/substrate_0" "$out/$name" "$v" 0.002 2e-4 "${linear[@]}"
    order=$((order + 1))
  done

  # Precision at the extremes (core/precision.hpp): mixed precision keeps positions in double,
  # so the 0.0002 mm/s substrate's 1e-13 m steps are kept as in double; float would round them
  # away (2.3e-10 m between float coordinates near 3 mm) and is refused before any output.
  # Its control is the rest branch in mixed precision too: float pair sums move the liquid by
  # more than the 1.8e-10 m the substrate travels, so only a mixed control takes them out.
  local mixed=(--set 'discretisation.precision="mixed"')
  run_case substrate_0_mixed "$threads" "$cases/tube_quick.toml" "${branch_set[@]}" \
    --set "motion[0].velocity=[0.0, 0.0]" "${mixed[@]}"
  verdict 16.0 substrate_0_mixed "tube branch at rest in mixed precision (the control of the next)" \
    "exit 0" 0 finite "$out/substrate_0_mixed"
  name=substrate_0.0002mm_s_mixed
  run_case "$name" "$threads" "$cases/tube_quick.toml" "${branch_set[@]}" \
    --set "motion[0].velocity=[0.0, 2e-7]" "${mixed[@]}"
  verdict 16.1 "$name" "the 0.0002 mm/s branch in mixed precision (double positions, float pair sums)" \
    "exit 0; as in double: substrate displaced by v (t - t0 - ramp/2) to rounding, liquid and contact line follow, response / v = the 20 mm/s run's (0.10: float noise ~1e-11 m)" \
    0 substrate "$out/substrate_0_mixed" "$out/$name" 2e-7 0.002 2e-4 "$out/substrate_20mm_s:2e-2:0.10"
  name=substrate_0.0002mm_s_float
  run_case "$name" "$threads" "$cases/tube_quick.toml" "${branch_set[@]}" \
    --set "motion[0].velocity=[0.0, 2e-7]" --set 'discretisation.precision="float"'
  verdict 17 "$name" "the same branch in float precision (the state rounded to float every step)" \
    "exit 2 before any output: the error names the file, the motion and precision, and points to mixed" \
    2 refused "$out/$name.stderr" "$out/$name" "cannot move group 'substrate'" \
    'precision = "mixed"'
}

# ---- lane 2: a single particle, a one-particle layer, sound speed, sigma x 10, fixed time step ---
lane_others() {
  run_case single_fall 1 "$ext/single_particle.toml"
  verdict 01 single_fall "one fluid particle, gravity, 0.4 s" \
    "exit 0; y = y0 - g t^2/2 and vy = -g t to rounding (leapfrog is exact for constant a)" 0 \
    single_fall "$out/single_fall"
  run_case single_exit 1 "$ext/single_particle.toml" --set time.end=0.6
  verdict 02 single_exit "the same, time.end = 0.6 s (it falls out of the domain at 0.4527 s)" \
    "exit 3: 'left the domain' naming id 0, the step after the crossing, its position and velocity; last good snapshot kept, no checkpoint" 3 \
    single_exit "$out/single_exit" "$out/single_exit.stdout"

  run_case layer 1 "$ext/one_particle_layer.toml"
  verdict 03 layer "a block one particle thick: 40-particle row on a Monaghan-Kajtar substrate (K = g L0), gravity" \
    "exit 0; every particle at the analytic wall-force/gravity balance (1e-4 L0), no sideways drift" 0 \
    layer "$out/layer"
  run_case layer_noclamp 1 "$ext/one_particle_layer.toml" --set physics.clamp_negative_pressure=false
  verdict 04 layer_noclamp "the same row, physics.clamp_negative_pressure = false" \
    "exit 0; the deficient row density gives EOS tension (-14 kPa) that contracts the row; finite" 0 \
    layer_noclamp "$out/layer_noclamp"

  # Sound speed at 10 and 3 V_max: a small dam break (water_column.toml, H = 0.3 m, V_max =
  # sqrt(2 g H) = 2.43 m/s), and at 3 V_max also a taller one (H = 0.4 m, V_max = 2.80 m/s).
  run_case c_10vmax "$threads" "$ext/water_column.toml" \
    --set material.water.sound_speed=24.3 --set material.wall.sound_speed=24.3
  verdict 05 c_10vmax "0.15 x 0.3 m dam break, c = 24.3 m/s = 10 sqrt(2 g H) (both materials)" \
    "exit 0; max compression within 2x of (V_max/c)^2 (~1 %); no fluid particle more than L0/4 inside a wall" 0 \
    column "$out/c_10vmax" 24.3 0.3 "{rc}" "$out/c_10vmax.stdout" strict
  run_case c_3vmax "$threads" "$ext/water_column.toml" \
    --set material.water.sound_speed=7.28 --set material.wall.sound_speed=7.28
  verdict 06.1 c_3vmax "the same, c = 7.28 m/s = 3 sqrt(2 g H)" \
    "stops (exit 3): a particle goes through the 3-layer wall, 'left the domain' naming walls and the sound speed; or runs with compression within 2x of (V_max/c)^2 (~11 %)" "0|3" \
    column "$out/c_3vmax" 7.28 0.3 "{rc}" "$out/c_3vmax.stdout" lax
  run_case c_3vmax_tall "$threads" "$ext/water_column.toml" \
    --set "block.column.max=[0.2, 0.4]" --set "wall.tank.max=[0.8, 0.45]" \
    --set "domain.max=[0.83, 0.8]" --set time.end=0.25 \
    --set material.water.sound_speed=8.4 --set material.wall.sound_speed=8.4
  verdict 06.2 c_3vmax_tall "0.2 x 0.4 m column in a 0.8 m tank, c = 8.4 m/s = 3 sqrt(2 g H)" \
    "runs (exit 0) with compression within 2x of (V_max/c)^2 (~11 %), or stops as above; above 10 % compression the one-time compression warning" "0|3" \
    column "$out/c_3vmax_tall" 8.4 0.4 "{rc}" "$out/c_3vmax_tall.stdout" lax

  # Surface tension x 10 (cases/laplace_drop.toml, a drop of 12 L0, relaxation 0.2 ms).
  local sigma_set=(--set block.drop.radius=3e-4 --set "pair_force.strength[0].s=0.372"
                   --set time.end=2.5e-4 --set time.relax_time=2e-4 --set output.snapshot_interval=2.5e-5)
  run_case sigma_x10 "$threads" "$cases/laplace_drop.toml" "${sigma_set[@]}"
  verdict 07 sigma_x10 "laplace_drop, s_ll x 10 (sigma 0.073 -> 0.73 N/m), c = 10 m/s kept" \
    "exit 0; dt drops to the capillary limit; core compressed as the Tait/virial balance predicts (~24 %: c too low for this sigma) and the compression warning" 0 \
    sigma "$out/sigma_x10" 10 3e-4 2e-4
  run_case sigma_x10_c "$threads" "$cases/laplace_drop.toml" "${sigma_set[@]}" \
    --set material.liquid.sound_speed=31.6227766
  verdict 08 sigma_x10_c "the same with c x sqrt(10) = 31.6 m/s" \
    "exit 0; acoustic dt limit again; compression back to the sigma x 1 value (3.3 %, Tait/virial balance)" 0 \
    sigma "$out/sigma_x10_c" 31.6227766 3e-4 2e-4

  # Fixed time step at 1x and 2x the stable limit (cases/hydrostatic_tank.toml, 0.2 m wide and
  # 0.3 m deep, relaxed for 0.2 s). The limit is what the adaptive step takes (safety 1): read
  # from a one-step run.
  local tank_set=(--set "block.column.max=[0.2, 0.3]" --set "wall.tank.max=[0.2, 0.35]"
                  --set "domain.max=[0.23, 0.4]" --set time.relax_time=0.2 --set time.end=0.25
                  --set output.snapshot_interval=0.0125)
  run_case dt_probe "$threads" "$cases/hydrostatic_tank.toml" "${tank_set[@]}" --set time.max_steps=1
  local limit="" m dt ref expected
  [ "$rc" -eq 0 ] && limit=$("${check[@]}" dt_probe "$out/dt_probe")
  if [ -z "$limit" ]; then
    echo "FAIL dt_probe: no adaptive dt (exit $rc)"
    touch "$out/rows/09.fail"
    limit=1.625e-4
  fi
  echo "     stable limit reported by the adaptive step: $limit s"
  for m in 1 2; do
    dt=$(/usr/bin/python3 -c "print(repr($m * $limit))")
    run_case "dt_${m}x" "$threads" "$cases/hydrostatic_tank.toml" "${tank_set[@]}" --set time.dt="$dt"
    ref=()
    if [ "$m" -eq 1 ]; then
      expected="exit 0, no warning; p = rho0 g (H - y) in the bulk (slope 5 %, H one spacing)"
    else
      ref=("$out/dt_1x")
      expected="exit 0 with the warning 'fixed dt exceeds the acoustic (0.25 h/c) limit' and its value; the same hydrostatic answer"
    fi
    verdict "09.$m" "dt_${m}x" "hydrostatic tank 0.2 x 0.3 m, time.dt = $m x the adaptive dt ($limit s)" \
      "$expected" 0 tank "$out/dt_${m}x" "$limit" "$m" "${ref[@]}"
  done
}

if [ "$jobs" -ge 2 ]; then
  lane_tube &
  lane=$!
  lane_others
  wait $lane
else
  lane_others
  lane_tube
fi

suite_end=$(date +%s.%N)
total=$(awk -v a="$suite_start" -v b="$suite_end" 'BEGIN { printf "%.0f", b - a }')
failures=$(find "$out/rows" -name '*.fail' | wc -l)
if [ "$jobs" -ge 2 ]; then
  how="two lanes side by side, 1 thread per run"
else
  how="one case at a time, $threads threads per run (1 for the single-particle and one-row cases)"
fi
{
  echo "| case | what was set | expected | actual | run time |"
  echo "|---|---|---|---|---|"
  for row in $(find "$out/rows" -name '*.row' | sort); do cat "$row"; done
  echo
  echo "Total $total s ($how); $failures failure(s)."
} >"$out/extremes.md"
echo
cat "$out/extremes.md"
if [ "$failures" -ne 0 ]; then
  echo "FAILED: $failures case(s)"
  exit 1
fi
echo "all extremes cases passed"
