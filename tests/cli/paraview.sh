#!/usr/bin/env bash
# The quick tube for 4 ms (fluid, walls, a moving group, 5 snapshots), then opened in ParaView
# with each XDMF reader (tests/cli/paraview_check.py, docs/output_format.md "ParaView").
#   paraview.sh CAPSPH PVPYTHON XVFB_RUN WORK_DIR
set -euo pipefail
capsph=$1 pvpython=$2 xvfb_run=$3 work=$4
here=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$work"
"$capsph" run "$here/cases/tube_quick.toml" --out "$work" --quiet --threads 1 --set time.end=0.004 >/dev/null
"$xvfb_run" -a "$pvpython" --force-offscreen-rendering "$here/tests/cli/paraview_check.py" "$work"
