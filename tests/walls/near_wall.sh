#!/usr/bin/env bash
# The near-wall structure of the quick tube after a short relaxation, on the case's wall (the
# extrapolated model: a clean first row) and on the repulsive model it replaces (the collapsed
# skin, which the same measure must catch); each run's record must state its wall physics.
#   near_wall.sh CAPSPH WORK_DIR
set -euo pipefail
capsph=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
tube=$here/../../cases/tube_quick.toml
rm -rf "$work" && mkdir -p "$work"
# 3 ms: the old wall's skin forms within 2 ms and stands unchanged to 40 ms (docs/walls.md).
short=(--set time.end=0.003 --set output.snapshot_interval=0.003 --quiet)
"$capsph" run "$tube" --out "$work/extrapolated" "${short[@]}"
"$capsph" run "$tube" --out "$work/repulsive" "${short[@]}" \
  --set 'boundary.model="repulsive"' --set repulsive_wall.range=0.0
status=0
/usr/bin/python3 "$here/check_near_wall.py" "$work/extrapolated" extrapolated clean || status=1
/usr/bin/python3 "$here/check_near_wall.py" "$work/repulsive" repulsive skin || status=1
exit $status
