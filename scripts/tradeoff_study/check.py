"""Checks the files of a sweep as a reader would find them (the smoke test's assertions).

    /usr/bin/python3 scripts/tradeoff_study/check.py OUT_DIR [EXPECTED_ROWS]
"""
import csv
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from problems import MEASURED  # noqa: E402

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def check(out, expected_rows=None):
    """A list of what is wrong with OUT's tradeoff.{json,csv,md} and the PNG (empty: all fine)."""
    bad = []
    paths = {n: os.path.join(out, n) for n in
             ("tradeoff.json", "tradeoff.csv", "tradeoff.md", "tradeoff_pareto.png")}
    for name, path in paths.items():
        if not os.path.isfile(path) or os.path.getsize(path) == 0:
            bad.append(f"{name}: missing or empty")
    if bad:
        return bad
    with open(paths["tradeoff.json"]) as f:
        data = json.load(f)
    runs = data.get("runs", [])
    with open(paths["tradeoff.csv"], newline="") as f:
        table = list(csv.DictReader(f))
    if expected_rows is not None and len(runs) != expected_rows:
        bad.append(f"tradeoff.json: {len(runs)} runs, expected {expected_rows}")
    if len(table) != len(runs):
        bad.append(f"tradeoff.csv: {len(table)} rows against {len(runs)} runs in the JSON")
    md = open(paths["tradeoff.md"]).read()
    for r in table:
        where = f"row {r.get('problem')} {r.get('label')}"
        if not r.get("status"):
            bad.append(f"{where}: no status")
        try:
            cpu = float(r["cpu_s"])
            if not (math.isfinite(cpu) and cpu >= 0):
                bad.append(f"{where}: cpu_s {r['cpu_s']}")
        except (KeyError, ValueError):
            bad.append(f"{where}: cpu_s does not parse")
        if r.get("status") in MEASURED:
            try:
                if not math.isfinite(float(r["measured"])):
                    bad.append(f"{where}: status {r['status']} but measured is {r['measured']}")
            except (KeyError, ValueError):
                bad.append(f"{where}: status {r['status']} but measured does not parse")
            if not r.get("code_version"):
                bad.append(f"{where}: measured but no code_version from its run record")
            if r.get("reference") and not r.get("error_rel"):
                bad.append(f"{where}: a reference but no error")
        if f"| {r.get('label')} |" not in md:
            bad.append(f"{where}: not in tradeoff.md")
    for problem in sorted({r["problem"] for r in table}):
        if not any(r["problem"] == problem and r["status"] in MEASURED for r in table):
            bad.append(f"{problem}: no setting was measured")
    if "## Recommendations" not in md:
        bad.append("tradeoff.md: no recommendation section")
    with open(paths["tradeoff_pareto.png"], "rb") as f:
        if f.read(8) != PNG_SIGNATURE:
            bad.append("tradeoff_pareto.png: not a PNG")
    return bad


if __name__ == "__main__":
    problems = check(sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else None)
    for p in problems:
        print("tradeoff check:", p)
    sys.exit(1 if problems else 0)
