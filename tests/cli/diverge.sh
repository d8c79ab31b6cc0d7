#!/usr/bin/env bash
# A diverging run (docs/reliability.md): exit 3, the diagnosis and the last good snapshot named,
# that snapshot and every other file complete, and no checkpoint of the bad state.
#   diverge.sh CAPSPH SCENE WORK_DIR [--set ...]   (the --set values must make it diverge)
set -uo pipefail
capsph=$1 scene=$2 out=$3
shift 3
rm -rf "$out"
"$capsph" run "$scene" --out "$out" --quiet "$@" >"$out.stdout" 2>"$out.stderr"
rc=$?
fail() { echo "FAIL: $*"; cat "$out.stdout" "$out.stderr"; exit 1; }
[ $rc -eq 3 ] || fail "exit $rc, expected 3"
kept=$(grep -o "The last good snapshot is kept: [^ ]*" "$out.stdout" | sed 's/.*kept: //')
[ -n "$kept" ] && [ -f "$kept" ] || fail "no last good snapshot named"
grep -q '^status = "failed: .*The last good snapshot is kept' "$out/run.toml" ||
  fail "run.toml does not name the last good snapshot"
[ ! -e "$out/checkpoint.h5" ] || fail "a checkpoint of the diverged state was written"
/usr/bin/python3 - "$out" "$kept" "$(dirname "$0")/../../scripts" <<'PY' || fail "output does not read back"
import os, sys, h5py
out, kept = sys.argv[1], sys.argv[2]
sys.path.insert(0, sys.argv[3])
import capsph_snapshot
for root, _, files in os.walk(out):
    for name in files:
        assert ".tmp." not in name, name
        if name.endswith(".h5"):
            with h5py.File(os.path.join(root, name), "r") as f:
                f.visititems(lambda n, o: o[()] if isinstance(o, h5py.Dataset) else None)
import numpy as np
state = capsph_snapshot.read_state(kept)
assert all(np.isfinite(state[k]).all() for k in ("x", "y", "vx", "vy", "rho"))
PY
echo "ok: exit 3, kept $(basename "$kept")"
