#!/usr/bin/env bash
# capsph study over MPI ranks (docs/study.md, "Over MPI") on the smoke study
# (tests/study/smoke_study.toml, 18 runs of a 120-particle tube, rest branches included), with
# 2 ranks:
#   1. the single-process study, the reference;
#   2. 2 ranks, rank 1 unable to write more than 4 KiB to a file (ulimit -f in an MPMD launch;
#      the ranks talk over TCP, as shared memory would need bigger files): every run of rank 1
#      fails, the study exits 1 naming each failed run with its rank, rank 0 relaxed once and its
#      runs completed;
#   3. the same command with 2 healthy ranks resumes: the failed runs run, the others and the
#      relaxation are reused;
#   4. the resumed study equals the single-process one bit for bit: study.csv and fits.csv (all
#      but the wall_seconds column) and every run's snapshots, series and checkpoint.
#   study_mpi.sh MPIEXEC CAPSPH WORK_DIR
set -uo pipefail
mpiexec=$1 capsph=$2 work=$3
here=$(cd "$(dirname "$0")/.." && pwd)
study=$here/study/smoke_study.toml
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
# Root may run mpirun only when it says so; 2 ranks on a machine with fewer free slots need
# --oversubscribe.
launch=("$mpiexec" --oversubscribe)
[ "$(id -u)" -eq 0 ] && launch+=(--allow-run-as-root)
args=(study "$study" --jobs 1 --no-figures)

"$capsph" "${args[@]}" --out "$work/single" >"$work/single.txt" 2>&1 ||
  { cat "$work/single.txt"; fail "the single-process study exited $?"; }
runs=$(ls -d "$work"/single/runs/*/ | grep -vc '/relax/$')  # the plan's runs, the relaxation not

"${launch[@]}" --mca btl self,tcp -np 1 "$capsph" "${args[@]}" --out "$work/mpi" : \
  -np 1 bash -c "ulimit -f 4; exec \"$capsph\" $(printf '%q ' "${args[@]}") --out \"$work/mpi\"" \
  >"$work/failing.txt" 2>&1
rc=$?
[ $rc -eq 1 ] || { cat "$work/failing.txt"; fail "2 ranks with rank 1 failing: exit $rc, expected 1"; }
[ "$(grep -c 'relaxing the scene' "$work/failing.txt")" -eq 1 ] || fail "not relaxed exactly once"
failed=$(grep -c 'FAILED on rank 1 (' "$work/failing.txt")
[ "$failed" -ge 1 ] || { cat "$work/failing.txt"; fail "no run reported as failed on rank 1"; }
grep -q 'FAILED on rank 0' "$work/failing.txt" && fail "a run failed on the healthy rank 0"
echo "failing rank: exit 1, $failed runs reported failed on rank 1"

"${launch[@]}" -np 2 "$capsph" "${args[@]}" --out "$work/mpi" >"$work/resumed.txt" 2>&1 ||
  { cat "$work/resumed.txt"; fail "the resumed study exited $?"; }
grep -q "$failed runs ran ($((runs - failed)) reused)" "$work/resumed.txt" ||
  { cat "$work/resumed.txt"; fail "the resumed study did not rerun exactly the $failed failed runs"; }
grep -q 'relaxing the scene' "$work/resumed.txt" && fail "the resumed study relaxed again"

for f in study.csv fits.csv; do
  # wall_seconds is the last column of study.csv; fits.csv has none.
  strip() { grep -v '^#' "$1" | if [ "$f" = study.csv ]; then sed 's/,[^,]*$//'; else cat; fi; }
  diff <(strip "$work/single/$f") <(strip "$work/mpi/$f") >/dev/null || fail "$f differs"
done
for run in "$work"/single/runs/*/; do
  name=$(basename "$run")
  /usr/bin/python3 "$here/cli/check_restart.py" compare "$run" "$work/mpi/runs/$name" >/dev/null ||
    fail "run $name differs from the single-process study"
done
echo "ok: 2 ranks equal the single-process study bit for bit ($runs runs and the relaxation)"
