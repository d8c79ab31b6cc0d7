"""The Pareto plot: relative error against CPU seconds, log-log, one panel per problem.

A setting is on the front when no cheaper setting is more accurate. The reference setting
(error 0 by definition) and failed settings have no place on a log axis: they are drawn on
the panel's bottom and top edges with their own markers, so no run disappears.
"""
import math

import matplotlib
import matplotlib.ticker

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLOURS = {"default": "black", "L0": "tab:blue", "kernel": "tab:orange", "h_over_L0": "tab:green",
           "range_over_L0": "tab:red", "safety": "tab:purple", "sound_speed": "tab:brown",
           "precision": "tab:pink"}


def pareto_front(points):
    """(cpu, err) points not beaten by a cheaper, more accurate one, cheapest first."""
    front, best = [], math.inf
    for cpu, err in sorted(points):
        if err < best:
            front.append((cpu, err))
            best = err
    return front


def draw(problems, rows, refs, path):
    fig, axes = plt.subplots(1, len(problems), figsize=(6 * len(problems), 5.2), squeeze=False)
    for ax, p in zip(axes[0], problems):
        mine = [r for r in rows if r["problem"] == p.name and r.get("cpu_s", 0) > 0]
        errs = [100 * r["error_rel"] for r in mine if r.get("error_rel")]
        lo = min(errs) / 3 if errs else 1e-3
        hi = max(errs) * 3 if errs else 1.0
        points = []
        for r in mine:
            err = r.get("error_rel")
            colour = COLOURS.get(r["knob"], "grey")
            if err is None:
                if r["cpu_s"] < 0.5:  # rejected before running (e.g. an unknown key): no cost to show
                    continue
                y, marker = hi, "x"
            elif err == 0:
                y, marker = lo, "v"
            else:
                y, marker = 100 * err, "o"
                points.append((r["cpu_s"], y))
            ax.scatter(r["cpu_s"], y, c=colour, marker=marker, s=36, zorder=3)
            # The status up to its first detail: "not measured", "bad input" (a refusal's
            # message is in the tables, too long for a label).
            status = r["status"].split(" (")[0].split(":")[0]
            ax.annotate(r["label"] if err is not None else f"{r['label']} ({status})",
                        (r["cpu_s"], y), fontsize=6.5, xytext=(3, 3), textcoords="offset points")
        front = pareto_front(points)
        if front:
            xs, ys = zip(*front)
            ax.step(xs, ys, where="post", color="grey", lw=1, zorder=2, label="Pareto front")
            ax.legend(loc="lower left", fontsize=7)
        ref, source = refs[p.name]
        ref_text = "—" if ref is None else f"{ref:.5g} {p.unit}"
        ax.set(xscale="log", yscale="log", xlabel="CPU s (one thread)", ylabel="relative error (%)",
               title=f"{p.title}\nreference {ref_text} ({source})", ylim=(lo / 1.5, hi * 1.5))
        ax.title.set_fontsize(9)
        # CPU spans about one decade per panel: label the minor ticks too
        ax.xaxis.set_minor_formatter(matplotlib.ticker.LogFormatter(labelOnlyBase=False,
                                                                    minor_thresholds=(2, 0.5)))
        ax.tick_params(axis="x", which="minor", labelsize=7)
        ax.grid(True, which="both", lw=0.3, alpha=0.5)
    fig.text(0.01, 0.01, "o measured   v the reference setting (error 0)   x failed or not measured",
             fontsize=7)
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    fig.savefig(path, dpi=130)
    plt.close(fig)
