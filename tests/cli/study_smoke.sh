#!/usr/bin/env bash
# capsph study end to end on a tiny tube (tests/study/smoke_study.toml, 18 runs of ~1 s):
# the study completes, writes study.csv (a row per run), fits.csv (a row per direction with and
# without eta*) and summary.txt; a second call reruns nothing and draws the figures; a bad study
# file exits 2 naming the file and key and writes nothing.
#   study_smoke.sh CAPSPH WORK_DIR
set -euo pipefail
capsph=$1 work=$2
here=$(cd "$(dirname "$0")/.." && pwd)
study=$here/study/smoke_study.toml
rm -rf "$work" && mkdir -p "$work"

"$capsph" study "$study" --out "$work/out" --jobs 2 --no-figures | tee "$work/first.txt"
runs=$(grep -vc '^#' "$work/out/study.csv")
[ "$runs" -eq 19 ] || { echo "study.csv: expected 18 rows and a header, got $runs lines"; exit 1; }
fits=$(grep -vc '^#' "$work/out/fits.csv")
[ "$fits" -eq 5 ] || { echo "fits.csv: expected 4 rows and a header, got $fits lines"; exit 1; }
grep -q "^# scene_text: |" "$work/out/study.csv"
grep -q "18 runs ran (0 reused)" "$work/out/summary.txt"
grep -q "^hysteresis with eta\*: theta_s advancing - receding = " "$work/out/summary.txt"
grep -q "^protocol: study.travel = " "$work/out/summary.txt"
[ -f "$work/out/runs/rest_eta/log.txt" ]
[ -f "$work/out/runs/advancing_eta_v0.04/log.txt" ]

# Second call: every run is reused; the figures are drawn when Debian's python3 is there.
"$capsph" study "$study" --out "$work/out" | tee "$work/second.txt"
grep -q "0 runs ran (18 reused)" "$work/second.txt"
if /usr/bin/python3 -c "import matplotlib, h5py, numpy" 2>/dev/null; then
  for f in theta_vs_time theta_vs_ca fit_advancing fit_receding tube_snapshot; do
    [ -s "$work/out/figures/$f.png" ] || { echo "missing figure $f.png"; exit 1; }
  done
fi

# A bad study file: exit code 2, the file and the key named, nothing written.
sed -e 's/^speeds = .*/speeds = [4e-2, -2e-2]/' \
    -e "s|^scene = .*|scene = \"$here/study/smoke_scene.toml\"|" "$study" > "$work/bad_study.toml"
set +e
"$capsph" study "$work/bad_study.toml" --out "$work/bad" 2> "$work/bad.txt"
rc=$?
set -e
[ "$rc" -eq 2 ] || { echo "bad study file: exit $rc, expected 2"; exit 1; }
grep -q "bad_study.toml:.*key 'study.speeds\[1\]': expected a positive number" "$work/bad.txt"
[ ! -e "$work/bad" ] || { echo "bad study file: output written"; exit 1; }
echo "1 passed, 0 failed"
