#!/usr/bin/env bash
# capsph study continues the runs a signal interrupted (src/study/run_cache.hpp): the study and
# its runs stopped by SIGTERM while they run (sent to the process group, as a terminal's Ctrl-C
# or a batch system's time limit reaches every process), each running run leaves its checkpoint;
# the same command then continues those runs (`capsph run --restart`) instead of starting them
# again, and its results equal an uninterrupted study's bit for bit: every column of study.csv
# but the wall time, and fits.csv.
#   study_resume.sh CAPSPH WORK_DIR
set -euo pipefail
capsph=$1 work=$2
here=$(cd "$(dirname "$0")/.." && pwd)
study=$here/study/resume_study.toml
rm -rf "$work" && mkdir -p "$work"

"$capsph" study "$study" --out "$work/whole" --jobs 2 --no-figures >"$work/whole.txt"

# The same study, stopped once its first run (the longest, the quasi-static one) has written its
# first periodic checkpoint, about a tenth of the way through its move.
setsid "$capsph" study "$study" --out "$work/cut" --jobs 2 --no-figures >"$work/cut.txt" 2>&1 &
pid=$!
checkpoint=$work/cut/runs/advancing_eta_quasi_static/checkpoint.h5
for _ in $(seq 1200); do
  [ -f "$checkpoint" ] && break
  sleep 0.05
done
kill -TERM -- "-$pid"
set +e
wait "$pid"
rc=$?
set -e
[ "$rc" -eq 143 ] || { echo "stopped study: exit $rc, expected 143"; cat "$work/cut.txt"; exit 1; }
grep -q '^status = "interrupted' "$work/cut/runs/advancing_eta_quasi_static/run.toml" ||
  { echo "the quasi-static run was not interrupted (it finished before the signal?)"; exit 1; }

"$capsph" study "$study" --out "$work/cut" --jobs 2 --no-figures | tee "$work/resumed.txt"
grep -Eq "runs, [0-9]+ to run \([1-9][0-9]* continued\)" "$work/resumed.txt" ||
  { echo "no run was continued"; exit 1; }
[ -s "$work/cut/runs/advancing_eta_quasi_static/log_resumed.txt" ]

strip() { grep -v '^#' "$1" | sed 's/,[^,]*$//'; }  # the rows, less the last column (wall time)
diff <(strip "$work/whole/study.csv") <(strip "$work/cut/study.csv") ||
  { echo "study.csv: a continued study differs from an uninterrupted one"; exit 1; }
diff <(grep -v '^#' "$work/whole/fits.csv") <(grep -v '^#' "$work/cut/fits.csv") ||
  { echo "fits.csv: a continued study differs from an uninterrupted one"; exit 1; }
echo "1 passed, 0 failed"
