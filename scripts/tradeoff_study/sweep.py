#!/usr/bin/python3
"""Speed-accuracy trade of capsph: error against CPU time on three reference problems.

    /usr/bin/python3 scripts/tradeoff_study/sweep.py [--capsph PATH] [--out DIR] [--jobs N] [--smoke]
                                       [--problems laplace_sigma,...] [--knobs L0,kernel,...]
                                       [--report-only] [--list]

Every setting changes one knob of the cases' default (docs/tradeoff.md) and runs the problem
with capsph on one OpenMP thread. Writes DIR/tradeoff.{json,csv,md} and tradeoff_pareto.png
(default DIR: output/tradeoff). --smoke: one tiny run per problem plus a precision row, then
the files are checked (scripts/tradeoff_study/check.py); this is the ctest entry. --report-only
redraws the table and the plot from DIR/tradeoff.json. --update-table rewrites the measured
table `capsph choose` reads (default data/tradeoff_table.toml) from a full sweep of every problem.
"""
import argparse
import concurrent.futures
import datetime
import json
import os
import shutil
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check  # noqa: E402
import plot  # noqa: E402
import report  # noqa: E402
import settings as ts  # noqa: E402
import table  # noqa: E402
from problems import PROBLEMS  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))  # the repository


def parse_args():
    a = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    a.add_argument("--capsph", default=os.environ.get("CAPSPH", os.path.join(ROOT, "build", "capsph")),
                   help="the capsph program (default: $CAPSPH, else build/capsph)")
    a.add_argument("--out", default="output/tradeoff", help="output directory (default output/tradeoff)")
    a.add_argument("--jobs", type=int, default=1,
                   help="runs at once (default 1: the CPU times stay those of an unshared core)")
    a.add_argument("--problems", default=",".join(p.name for p in PROBLEMS),
                   help="comma-separated subset of " + ",".join(p.name for p in PROBLEMS))
    a.add_argument("--knobs", default="", help="only these knobs (and the default setting): "
                   + ",".join(["L0", *ts.KNOB_VALUES]))
    a.add_argument("--smoke", action="store_true", help="tiny runs, then check the files (ctest)")
    a.add_argument("--report-only", action="store_true",
                   help="rewrite table, CSV and plot from OUT/tradeoff.json without running")
    a.add_argument("--update-table", nargs="?", const=os.path.join(ROOT, "data", "tradeoff_table.toml"),
                   default=None, metavar="FILE",
                   help="after a full sweep of every problem, rewrite the measured table `capsph choose` "
                        "reads (default FILE: data/tradeoff_table.toml)")
    a.add_argument("--list", action="store_true", help="print the settings and stop")
    args = a.parse_args()
    if args.update_table and (args.smoke or args.knobs or set(args.problems.split(",")) !=
                              {p.name for p in PROBLEMS}):
        a.error("--update-table needs the full sweep of every problem (no --smoke, --knobs or "
                "--problems): the table must describe each problem's default and every knob")
    return args


def plan(args, problems):
    """(problem, setting) pairs in run order."""
    knobs = set(filter(None, args.knobs.split(",")))
    out = []
    for p in problems:
        if args.smoke:
            out.append((p, p.base))
            if p is problems[0]:  # exercises the precision key, present or not
                out.append((p, ts.setting_of(p.base, "precision", "float")))
            continue
        for s in ts.sweep(p.base, p.spacings, p.knob_values):
            if not knobs or s.knob == "default" or s.knob in knobs:
                out.append((p, s))
    return out


def run_one(args, p, s):
    run_dir = os.path.join(args.out, "runs", p.name, s.slug)
    shutil.rmtree(run_dir, ignore_errors=True)
    row = {"problem": p.name, "knob": s.knob, "value": s.value, "label": s.label,
           "run_dir": os.path.relpath(run_dir, args.out)}
    row.update(p.run(args.capsph, ROOT, s, run_dir, args.smoke))
    return row


def remeasure(out, problems, rows, smoke):
    """Measures every stored run again (a changed window or a new column needs no rerun)."""
    by_name = {p.name: p for p in problems}
    for r in rows:
        p = by_name.get(r["problem"])
        run_dir = os.path.join(out, r["run_dir"])
        if p and os.path.isdir(run_dir):
            p.measure(r, run_dir, ts.setting_of(p.base, r["knob"], r["value"]), smoke)


def write_all(args, problems, rows, meta):
    refs = report.fill_errors(problems, rows)
    meta["references"] = {k: {"value": v, "source": src} for k, (v, src) in refs.items()}
    programs = [r for r in rows if r.get("build")]
    meta["program"] = {k: programs[0][k] for k in ("code_version", "git_description", "build")} \
        if programs else {}
    meta["total_cpu_s"] = sum(r.get("cpu_s", 0) for r in rows)
    report.write_data(args.out, rows, meta)
    png = "tradeoff_pareto.png"
    plot.draw(problems, rows, refs, os.path.join(args.out, png))
    with open(os.path.join(args.out, "tradeoff.md"), "w") as f:
        f.write(report.markdown(problems, rows, refs, meta, png))
    if args.update_table:
        print("tradeoff: measured table", table.write(args.update_table, problems, rows, refs,
                                                      args.out, meta, ROOT))


def main():
    args = parse_args()
    names = args.problems.split(",")
    problems = [p for p in PROBLEMS if p.name in names]
    if len(problems) != len(names):
        sys.exit(f"tradeoff: unknown problem in {names}; known: {[p.name for p in PROBLEMS]}")
    os.makedirs(args.out, exist_ok=True)
    if args.report_only:
        with open(os.path.join(args.out, "tradeoff.json")) as f:
            data = json.load(f)
        rows = data.pop("runs")
        remeasure(args.out, problems, rows, data["mode"] == "smoke")
        write_all(args, problems, rows, data)
        return 0
    todo = plan(args, problems)
    if args.list:
        for p, s in todo:
            print(f"{p.name:15s} {s.label}")
        return 0
    if not os.access(args.capsph, os.X_OK):
        sys.exit(f"tradeoff: no capsph program at {args.capsph} (--capsph or CAPSPH)")
    args.capsph = os.path.abspath(args.capsph)
    meta = {"mode": "smoke" if args.smoke else "full sweep", "command": " ".join(sys.argv),
            "started": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
            "jobs": args.jobs, "not_applicable": ts.NOT_APPLICABLE,
            "problems": {p.name: {"title": p.title, "unit": p.unit, "reference": p.reference_text}
                         for p in problems}}
    start = time.monotonic()
    rows = [None] * len(todo)
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        futures = {pool.submit(run_one, args, p, s): k for k, (p, s) in enumerate(todo)}
        for done, fut in enumerate(concurrent.futures.as_completed(futures), 1):
            k = futures[fut]
            rows[k] = row = fut.result()
            print(f"[{done}/{len(todo)}] {row['problem']} {row['label']}: {row['status']}, "
                  f"{report.fmt(row.get('measured'), 6)} {todo[k][0].unit}, "
                  f"{row['cpu_s']:.1f} CPU s", flush=True)
            meta["total_wall_s"] = time.monotonic() - start
            finished = [r for r in rows if r is not None]
            report.write_data(args.out, finished, {**meta, "complete": False})
    meta["total_wall_s"] = time.monotonic() - start
    meta["complete"] = True
    write_all(args, problems, rows, meta)
    print(f"tradeoff: {len(rows)} runs, {meta['total_cpu_s']:.0f} CPU s, "
          f"{meta['total_wall_s']:.0f} s wall; {args.out}/tradeoff.md")
    if args.smoke:
        bad = check.check(args.out, expected_rows=len(todo))
        for b in bad:
            print("tradeoff smoke:", b)
        return 1 if bad else 0
    return 0


if __name__ == "__main__":
    sys.exit(main())
