#!/usr/bin/env bash
# SIGINT and SIGTERM at random moments (docs/reliability.md): each interrupted run exits with
# 130 / 143 after writing a checkpoint, leaves only complete files (every one reads back, no
# temporary left), and `--restart` continues it. One SIGKILL follows: every file under a final
# name still reads back. The run completed through all the interruptions equals an
# uninterrupted run bit for bit (snapshots, series rows, final checkpoint). Then a restart with
# another scene, and one from a directory without a checkpoint, are refused (exit 2).
#   interrupt_restart.sh CAPSPH SCENE WORK_DIR [--set ...]
# CAPSPH_TEST_KILLS (default 4) interruptions at most; CAPSPH_TEST_SEED fixes the random times.
set -uo pipefail
capsph=$1 scene=$2 work=$3
shift 3
here=$(dirname "$0")
checker=("/usr/bin/python3" "$here/check_restart.py")
max_kills=${CAPSPH_TEST_KILLS:-4}
seed=${CAPSPH_TEST_SEED:-$$}
RANDOM=$seed
rm -rf "$work" && mkdir -p "$work"
reference=$work/reference run=$work/interrupted

fail() { echo "FAIL: $*"; [ -f "$work/log" ] && cat "$work/log"; exit 1; }

start=$SECONDS
"$capsph" run "$scene" --out "$reference" --quiet "$@" >"$work/log" 2>&1 ||
  fail "uninterrupted run exited with $?"
reference_seconds=$((SECONDS - start))
echo "uninterrupted run: ${reference_seconds} s (seed $seed)"

# Waits (at most 30 s) until the run is inside the program: a new run has created series.csv,
# a restart has said where it continues from. Signals before that are not under test.
wait_started() {
  local pid=$1 restarting=$2
  for _ in $(seq 300); do
    if [ "$restarting" = yes ]; then grep -q "continuing from" "$work/log" && return 0
    else [ -f "$run/series.csv" ] && return 0; fi
    kill -0 "$pid" 2>/dev/null || return 0
    sleep 0.1
  done
}

# Every other round on the Serial backend: a restart may change backend and threads. When the
# default backend is a GPU, whose last bits differ from the host's (docs/cuda.md), every round
# stays on it.
alternate=serial
[ "$("$capsph" --backends | head -1)" = cuda ] && alternate=cuda

kills=0 completed=no restarting=no round=0
while [ $kills -lt "$max_kills" ] && [ $completed = no ]; do
  round=$((round + 1))
  args=(--out "$run")
  [ $restarting = yes ] && args=(--restart "$run")
  [ $((round % 2)) -eq 0 ] && args+=(--backend "$alternate")
  "$capsph" run "$scene" "${args[@]}" --quiet --checkpoint-every 0.02 "$@" >"$work/log" 2>&1 &
  pid=$!
  wait_started $pid $restarting
  delay=$((RANDOM % 1200))  # ms
  sleep "$(printf '%d.%03d' $((delay / 1000)) $((delay % 1000)))"
  case $((RANDOM % 3)) in
    0) signals=(INT) ;;
    1) signals=(TERM) ;;
    2) signals=(INT TERM) ;;  # a second signal while the first is being handled
  esac
  for s in "${signals[@]}"; do kill -s "$s" $pid 2>/dev/null; sleep 0.05; done
  wait $pid
  rc=$?
  if [ $rc -eq 0 ]; then
    completed=yes  # the run ended before the signal
    echo "round $round: completed before SIG${signals[0]}"
    break
  fi
  case $rc in
    130) got=SIGINT ;;
    143) got=SIGTERM ;;
    *) fail "round $round: exit $rc after SIG${signals[*]}" ;;
  esac
  [[ " ${signals[*]} " == *" ${got#SIG} "* ]] || fail "round $round: exit $rc, sent ${signals[*]}"
  grep -q "$got received, stopping after step" "$work/log" || fail "round $round: no stop message"
  "${checker[@]}" check "$run" "interrupted by $got" >"$work/check" 2>&1 ||
    { cat "$work/check"; fail "round $round: output does not read back"; }
  kills=$((kills + 1))
  restarting=yes
  stopped=$(grep -o 'received, stopping after step [0-9]*' "$work/log" | grep -o '[0-9]*$')
  echo "round $round: SIG${signals[*]} after ${delay} ms: exit $rc ($got) after step $stopped; $(cat "$work/check")"
done

# One SIGKILL: no handler runs, but every file under a final name is complete, and the restart
# continues from the last checkpoint (rewriting, bit for bit, what came after it).
if [ $completed = no ] && [ $kills -gt 0 ]; then
  "$capsph" run "$scene" --restart "$run" --quiet --checkpoint-every 0.02 "$@" >"$work/log" 2>&1 &
  pid=$!
  wait_started $pid yes
  delay=$((RANDOM % 1200))
  sleep "$(printf '%d.%03d' $((delay / 1000)) $((delay % 1000)))"
  kill -s KILL $pid 2>/dev/null
  wait $pid 2>/dev/null  # (no "Killed" notice from the shell)
  rc=$?
  if [ $rc -eq 0 ]; then
    completed=yes
    echo "SIGKILL round: completed first"
  else
    [ $rc -eq 137 ] || fail "SIGKILL round: exit $rc"
    "${checker[@]}" readable "$run" >"$work/check" 2>&1 ||
      { cat "$work/check"; fail "SIGKILL round: a file under its final name does not read back"; }
    echo "SIGKILL after ${delay} ms: $(cat "$work/check")"
  fi
fi

if [ $completed = no ]; then
  "$capsph" run "$scene" --restart "$run" --quiet "$@" >"$work/log" 2>&1 ||
    fail "final restart exited with $?"
fi
"${checker[@]}" check "$run" "completed" >"$work/check" 2>&1 ||
  { cat "$work/check"; fail "completed output does not read back"; }
"${checker[@]}" compare "$reference" "$run" >"$work/check" 2>&1 ||
  { cat "$work/check"; fail "restarted run differs from the uninterrupted one"; }
echo "kills survived: $kills; $(cat "$work/check")"

# Refusals: another scene (exit 2, the difference named), no checkpoint (exit 2).
"$capsph" run "$scene" --restart "$run" --quiet "$@" --set time.end=0.5 >"$work/log" 2>&1
rc=$?
[ $rc -eq 2 ] && grep -q "differs: here '\[time\] end = 0.5'" "$work/log" ||
  fail "restart with another scene: exit $rc"
"$capsph" run "$scene" --restart "$work/nowhere" --quiet "$@" >"$work/log" 2>&1
rc=$?
[ $rc -eq 2 ] && grep -q "no checkpoint" "$work/log" && [ ! -e "$work/nowhere" ] ||
  fail "restart without a checkpoint: exit $rc"
echo "refusals ok; total $((SECONDS - start)) s"
