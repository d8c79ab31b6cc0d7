"""Errors against each problem's reference, the files of the sweep, and the recommendations.

Everything here is derived from the rows: the Markdown table, the recommendation sentences and
the Pareto plot change when the numbers do.
"""
import csv
import json
import math
import os

import recommend
from problems import MEASURED

CSV_COLUMNS = ["problem", "knob", "value", "label", "status", "exit_code", "measured", "unit",
               "scatter", "reference", "error_abs", "error_rel", "change_rel", "cpu_s", "wall_s", "steps", "theta_static",
               "code_version", "git_description", "build", "note", "run_dir"]


def finite(x):
    return isinstance(x, (int, float)) and math.isfinite(x)


def reference_of(problem, rows):
    """The known answer, or the measured value at the finest L0 of the sweep (None: not run)."""
    if problem.reference_value is not None:
        return problem.reference_value, "known"
    finest = min(problem.spacings)
    for r in rows:
        if r["knob"] == "L0" and math.isclose(r["value"], finest) and r["status"] in MEASURED:
            return r["measured"], r["label"]
    return None, "not run (the finest L0 is not in this sweep)"


def fill_errors(problems, rows):
    """Sets reference, error_abs and error_rel on every row; returns {problem: (value, source)}."""
    refs = {}
    for p in problems:
        mine = [r for r in rows if r["problem"] == p.name]
        ref, source = reference_of(p, mine)
        refs[p.name] = (ref, source)
        for r in mine:
            r["unit"], r["reference"] = p.unit, ref
            ok = ref is not None and r["status"] in MEASURED and finite(r.get("measured"))
            r["error_abs"] = abs(r["measured"] - ref) if ok else None
            r["error_rel"] = r["error_abs"] / abs(ref) if ok else None
    recommend.fill_changes(rows)
    return refs


def strict(x):
    """NaN and inf as null: the JSON stays readable by strict parsers."""
    if isinstance(x, float) and not math.isfinite(x):
        return None
    if isinstance(x, dict):
        return {k: strict(v) for k, v in x.items()}
    if isinstance(x, list):
        return [strict(v) for v in x]
    return x


def write_data(out, rows, meta):
    with open(os.path.join(out, "tradeoff.json"), "w") as f:
        json.dump(strict({**meta, "runs": rows}), f, indent=1, allow_nan=False)
    with open(os.path.join(out, "tradeoff.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, CSV_COLUMNS, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if r.get(k) is None else r.get(k)) for k in CSV_COLUMNS})


def fmt(x, digits=4):
    return "—" if not finite(x) else f"{x:.{digits}g}"


def noise_of(problem, rows, refs):
    """The angle's own scatter (std over its window) at the reference setting, else at the
    default; None for the Laplace problem, whose slope error is not a run-to-run scatter."""
    if problem.unit != "deg":
        return None
    mine = [r for r in rows if r["problem"] == problem.name]
    row = next((r for r in mine if r["label"] == refs[problem.name][1]), None) or \
        recommend.default_row(rows, problem.name)
    return row.get("scatter") if row else None


def ran(r):
    """False for a setting the program refused before running (its CPU time says nothing)."""
    return not (r["status"].startswith("bad input") or r["status"] == "not available in this build")


L0_RANKS = ("coarser L0", "finer L0", "finest L0")


def summary_key(r, rows):
    """Settings line up across problems by label, except L0, whose values differ per problem
    (each divides its own geometry): those line up by rank, coarsest first."""
    if r["knob"] != "L0":
        return r["label"]
    values = sorted({x["value"] for x in rows if x["problem"] == r["problem"] and x["knob"] == "L0"},
                    reverse=True)
    k = values.index(r["value"])
    return L0_RANKS[k] if k < len(L0_RANKS) else f"L0 #{k + 1}"


def summary(problems, rows):
    """One line per setting, one column pair per problem: the error (and the change against the
    default, in brackets) and the CPU time relative to the default."""
    head = "| setting | " + " | ".join(f"{p.quantity}: error (change) | CPU / default" for p in problems) + " |"
    out = [head, "|---|" + "---:|---:|" * len(problems)]
    keys = list(dict.fromkeys(summary_key(r, rows) for r in rows))
    for key in keys:
        cells = []
        for p in problems:
            r = next((x for x in rows if x["problem"] == p.name and summary_key(x, rows) == key), None)
            d = recommend.default_row(rows, p.name)
            if r is None or not ran(r):
                cells += ["—" if r is None else r["status"], "—"]
                continue
            err = (f"{recommend.pct(r.get('error_rel'))} ({recommend.pct(r.get('change_rel'))})"
                   if finite(r.get("measured")) else r["status"].split(" (")[0])
            if r["knob"] == "L0":
                err = f"{r['label'].split('=', 1)[1]}: {err}"
            cells += [err, fmt(r["cpu_s"] / d["cpu_s"], 2) if d and d["cpu_s"] > 0 else "—"]
        out.append(f"| {key} | " + " | ".join(cells) + " |")
    return out


def markdown(problems, rows, refs, meta, png_name):
    out = [f"# Speed-accuracy trade ({meta['mode']})", "",
           f"Program: capsph {meta['program'].get('code_version', '?')} "
           f"({meta['program'].get('git_description', '?')}), {meta['program'].get('build', '?')}; "
           f"every run on one OpenMP thread; CPU s = user + system time of the child processes. "
           f"Total {meta['total_cpu_s']:.0f} CPU s, {meta['total_wall_s']:.0f} s of wall time. "
           f"±: the measurement's own scatter (standard deviation of the angle over its averaging "
           f"window; standard error of the Laplace slope). Error: |measured - reference|.", "",
           "## Summary", ""] + summary(problems, rows) + [""]
    for p in problems:
        ref, source = refs[p.name]
        out += [f"## {p.title}", "",
                f"Reference: {fmt(ref, 6)} {p.unit} ({source}). {p.reference_text}.", "",
                f"| setting | {p.quantity} ({p.unit}) | ± | error ({p.unit}) | error | change vs default "
                f"| CPU s | CPU / default | wall s | status |",
                "|---|---:|---:|---:|---:|---:|---:|---:|---:|---|"]
        d = recommend.default_row(rows, p.name)
        for r in (r for r in rows if r["problem"] == p.name):
            ratio = r["cpu_s"] / d["cpu_s"] if d and d["cpu_s"] > 0 and ran(r) else None
            out.append(f"| {r['label']} | {fmt(r.get('measured'), 5)} | {fmt(r.get('scatter'), 2)} | "
                       f"{fmt(r.get('error_abs'), 2)} | {recommend.pct(r.get('error_rel'))} | "
                       f"{recommend.pct(r.get('change_rel'))} | {fmt(r['cpu_s'], 3) if ran(r) else '—'} | "
                       f"{fmt(ratio, 2)} | {fmt(r['wall_s'], 3) if ran(r) else '—'} | {r['status']} |")
        out.append("")
    out += ["## Recommendations (written by scripts/tradeoff_study/recommend.py from the numbers above)", ""]
    out += recommend.recommendations(problems, rows, lambda p: noise_of(p, rows, refs))
    out += ["", "Not applicable: " + "; ".join(f"{k}: {v}" for k, v in meta["not_applicable"].items()) + ".",
            "", f"![Pareto plot]({png_name})", ""]
    return "\n".join(out)
