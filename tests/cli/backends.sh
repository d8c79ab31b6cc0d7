#!/usr/bin/env bash
# The build's backends through the program: `capsph --backends` lists each known backend at most
# once, the default first; `--version` names the same list; a run on each listed backend records
# it in run.toml (a GPU build's cuda needs a GPU: without one the list is checked, the cuda run
# left out); an unknown backend is refused with exit 2 and the list in the message.
#   backends.sh CAPSPH SCENE WORK_DIR
set -uo pipefail
capsph=$1 scene=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }

backends=$("$capsph" --backends) || fail "--backends exited with $?"
[ -n "$backends" ] || fail "--backends printed nothing"
while read -r b; do
  case $b in cuda | openmp | serial) ;; *) fail "unknown backend '$b' listed" ;; esac
done <<<"$backends"
[ "$(sort <<<"$backends" | uniq -d)" = "" ] || fail "a backend listed twice: $backends"
list=$(paste -sd, <<<"$backends" | sed 's/,/, /g')
"$capsph" --version | grep -qF "backends: $list)" || fail "--version does not list '$list': $("$capsph" --version)"
echo "backends: $list"

for b in $backends; do
  if [ "$b" = cuda ] && ! nvidia-smi -L >/dev/null 2>&1; then
    echo "cuda: listed; no GPU here, not run"
    continue
  fi
  "$capsph" run "$scene" --backend "$b" --out "$work/$b" --quiet --set time.max_steps=2 \
    >"$work/$b.log" 2>&1 || { cat "$work/$b.log"; fail "run on $b exited with $?"; }
  grep -qx "backend = \"$b\"" "$work/$b/run.toml" || fail "run.toml of the $b run does not record it"
  echo "$b: ran, recorded"
done

"$capsph" run "$scene" --backend no_such_backend --out "$work/bad" --quiet >"$work/bad.log" 2>&1
rc=$?
[ $rc -eq 2 ] || fail "unknown backend: exit $rc"
grep -qF "this build has: $list" "$work/bad.log" || { cat "$work/bad.log"; fail "message does not list the backends"; }
[ ! -e "$work/bad" ] || fail "unknown backend: output written"
echo "unknown backend refused"
