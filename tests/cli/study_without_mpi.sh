#!/usr/bin/env bash
# A build without MPI (docs/study.md, "Over MPI"): `capsph --version` says so, and a study whose
# environment says an MPI launcher started 2 processes is refused with exit 2 and writes
# nothing (each process would run the whole study into the same directory); as a single
# process it still reads and plans the study.
#   study_without_mpi.sh CAPSPH WORK_DIR
set -uo pipefail
capsph=$1 work=$2
here=$(cd "$(dirname "$0")/.." && pwd)
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
"$capsph" --version | grep -q "^MPI: none (built without MPI" || fail "--version does not say there is no MPI"
OMPI_COMM_WORLD_SIZE=2 OMPI_COMM_WORLD_RANK=0 "$capsph" study "$here/study/smoke_study.toml" \
  --out "$work/out" >"$work/log" 2>&1
rc=$?
[ $rc -eq 2 ] || { cat "$work/log"; fail "exit $rc under a 2-process launch, expected 2"; }
grep -q "built without MPI, but an MPI launcher started 2 processes" "$work/log" || fail "no clear message"
[ ! -e "$work/out" ] || fail "output written"
"$capsph" study "$here/study/smoke_study.toml" --check >/dev/null || fail "--check as one process failed"
echo "ok: no MPI, said so, and refused 2 processes"
