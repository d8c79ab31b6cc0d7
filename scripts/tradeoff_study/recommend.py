"""Recommendations per use, written from the rows of a sweep (nothing here is a fixed claim).

Two questions per problem, because the default itself is not converged on every problem:
- at the case's resolution, which cheaper numerics give the same answer as the default
  (change against the default within 1 % / 5 %)?
- which setting is cheapest within 1 % / 5 % of the reference?
A setting that lands near the reference only because it moves the answer further than the
default's own error (e.g. a wider kernel shifting the angle by the same amount as halving L0) is
flagged as compensation: it is close here, not converged.
"""
import math

THRESHOLDS = (0.01, 0.05)


def finite(x):
    return isinstance(x, (int, float)) and math.isfinite(x)


def pct(x):
    return f"{100 * x:.2g} %" if finite(x) else "—"


def default_row(rows, problem):
    return next((r for r in rows if r["problem"] == problem and r["knob"] == "default"), None)


def fill_changes(rows):
    """change_rel: |measured - default's measured| / |default's measured|."""
    for r in rows:
        d = default_row(rows, r["problem"])
        ok = d and finite(d.get("measured")) and finite(r.get("measured")) and d["measured"] != 0
        r["change_rel"] = abs(r["measured"] - d["measured"]) / abs(d["measured"]) if ok else None


def cheapest(rows, key, threshold, keep=lambda r: True):
    ok = [r for r in rows if finite(r.get(key)) and r[key] <= threshold and keep(r)]
    return min(ok, key=lambda r: r["cpu_s"]) if ok else None


def is_compensation(r, d, default_spacing):
    """Closer to the reference than the default, but by moving the answer further than the
    default's own error (not a finer L0): close here, not shown to be converged. A setting
    further from the reference than the default is simply worse, not a compensation."""
    refining = r["knob"] == "L0" and r["value"] < default_spacing
    return (not refining and r is not d and finite(r.get("error_abs")) and finite(d.get("error_abs"))
            and r["error_abs"] < d["error_abs"] and abs(r["measured"] - d["measured"]) > d["error_abs"])


def describe(r, d, unit):
    speed = d["cpu_s"] / r["cpu_s"] if r["cpu_s"] > 0 else math.nan
    return (f"`{r['label']}`: {r['cpu_s']:.3g} CPU s ({speed:.2f}x the default's speed), "
            f"change {pct(r.get('change_rel'))}, error {pct(r.get('error_rel'))}")


def per_problem(p, rows, noise):
    mine = [r for r in rows if r["problem"] == p.name]
    d = default_row(rows, p.name)
    if not d or not finite(d.get("measured")):
        return [f"- **{p.title}**: the default setting was not measured"]
    out = [f"- **{p.title}** (default {d['cpu_s']:.3g} CPU s, error {pct(d.get('error_rel'))} "
           f"against the reference):"]
    for thr in THRESHOLDS:
        r = cheapest(mine, "change_rel", thr)
        out.append(f"  - same answer as the default within {100 * thr:g} %: " + describe(r, d, p.unit))
    for thr in THRESHOLDS:
        r = cheapest(mine, "error_rel", thr)
        if r is None:
            out.append(f"  - within {100 * thr:g} % of the reference: no setting of this sweep")
            continue
        notes = []
        if is_compensation(r, d, p.base.spacing):
            notes.append(f"by compensation: it moves the answer by "
                         f"{abs(r['measured'] - d['measured']):.2g} {p.unit} from the default, more than "
                         f"the default's own error")
            honest = cheapest(mine, "error_rel", thr, lambda x: not is_compensation(x, d, p.base.spacing))
            if honest:
                notes.append("cheapest without compensation: " + describe(honest, d, p.unit))
        if finite(noise) and thr * abs(r["reference"]) < 2 * noise:
            notes.append(f"indicative: {100 * thr:g} % is less than twice the angle's own scatter "
                         f"({noise:.2g} {p.unit})")
        out.append(f"  - within {100 * thr:g} % of the reference: " + describe(r, d, p.unit)
                   + (f" ({'; '.join(notes)})" if notes else ""))
    return out


def across(problems, rows):
    """Single knob changes that keep every problem's answer within a threshold of its default."""
    out = []
    labels = [r["label"] for r in rows if r["problem"] == problems[0].name]
    base = sum(default_row(rows, p.name)["cpu_s"] for p in problems if default_row(rows, p.name))
    for thr in THRESHOLDS:
        good = []
        for label in labels:
            mine = [next((r for r in rows if r["problem"] == p.name and r["label"] == label), None)
                    for p in problems]
            if all(r and finite(r.get("change_rel")) and r["change_rel"] <= thr for r in mine):
                good.append((sum(r["cpu_s"] for r in mine), label, max(r["change_rel"] for r in mine)))
        good.sort()
        text = ", ".join(f"`{l}` ({c / base:.2f}x the default's CPU, largest change {pct(e)})"
                         for c, l, e in good[:4] if l != "default") if base > 0 else ""
        out.append(f"- Every problem within {100 * thr:g} % of its default, cheapest first: "
                   + (text or "none"))
    return out


def recommendations(problems, rows, noise_of):
    """noise_of(problem): the scatter of its angle near the reference (None: not an angle)."""
    fill_changes(rows)
    lines = []
    for p in problems:
        lines += per_problem(p, rows, noise_of(p))
    return lines + across(problems, rows)
