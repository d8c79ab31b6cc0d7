#!/usr/bin/env bash
# Bad input through the program: a clear message naming the file, exit code 2, and no output.
#   bad_input.sh CAPSPH MALFORMED_DIR WORK_DIR
set -uo pipefail
capsph=$1 corpus=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
failures=0 tried=0
for scene in "$corpus"/*.toml; do
  tried=$((tried + 1))
  out=$work/out_$(basename "$scene" .toml)
  "$capsph" run "$scene" --out "$out" --quiet >"$work/stdout" 2>"$work/stderr"
  rc=$?
  if [ $rc -ne 2 ] || ! grep -q "$(basename "$scene")" "$work/stderr" || [ -e "$out" ]; then
    echo "FAIL $scene: exit $rc, output exists: $([ -e "$out" ] && echo yes || echo no)"
    cat "$work/stderr"
    failures=$((failures + 1))
  fi
done
# An output directory that cannot be created: exit 1, the path in the message.
good=$(dirname "$0")/../../cases/default.toml
"$capsph" run "$good" --out /proc/capsph-cannot-write --quiet >"$work/stdout" 2>"$work/stderr"
rc=$?
tried=$((tried + 1))
if [ $rc -ne 1 ] || ! grep -q "/proc/capsph-cannot-write" "$work/stderr"; then
  echo "FAIL unwritable output: exit $rc"; cat "$work/stderr"; failures=$((failures + 1))
fi
# --start-from a checkpoint that is missing, or of another set of particles: exit 2, the path in
# the message, no output directory.
tube=$(dirname "$0")/../../cases/tube_quick.toml
"$capsph" run "$good" --out "$work/relax" --quiet --set time.max_steps=2 >/dev/null 2>&1
for from in "$work/no_such_run" "$work/relax"; do
  tried=$((tried + 1))
  "$capsph" run "$tube" --start-from "$from" --out "$work/branch" --quiet >"$work/stdout" 2>"$work/stderr"
  rc=$?
  if [ $rc -ne 2 ] || ! grep -q "$from" "$work/stderr" || [ -e "$work/branch" ]; then
    echo "FAIL --start-from $from: exit $rc"; cat "$work/stderr"; failures=$((failures + 1))
  fi
done
# A bad command line: exit 2.
"$capsph" run "$good" --threads -3 >/dev/null 2>&1
rc=$?
tried=$((tried + 1))
[ $rc -eq 2 ] || { echo "FAIL bad --threads: exit $rc"; failures=$((failures + 1)); }
echo "$((tried - failures)) passed, $failures failed"
[ $failures -eq 0 ]
