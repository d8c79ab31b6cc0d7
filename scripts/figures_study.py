#!/usr/bin/python3
"""Figures of a `capsph study` (docs/study.md): run with Debian's /usr/bin/python3, which sees
python3-matplotlib, -h5py and -numpy.

    /usr/bin/python3 scripts/figures_study.py STUDY_OUT

writes into STUDY_OUT/figures:
  theta_vs_time.png   probe-mean contact angle vs time of every run
  theta_vs_travel.png the same vs the contact line's travel in lattice spacings, while it moves
                      (the stick-slip over the solid lattice has a period of one spacing)
  theta_vs_ca.png     dynamic angle vs Ca, with and without the interfacial force (paper Fig. 4a)
  fit_advancing.png   |cos theta_s - cos theta_d| vs Ca with the fitted power laws (Fig. 4b)
  fit_receding.png    the same for receding (Fig. 4c)
  tube_snapshot.png   the particles of the last snapshot of one run, by kind and pressure
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_csv(path):
    """Rows of a capsph CSV file (comment lines start with '#') as dicts of strings."""
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def save(fig, path):
    """Write atomically like every capsph output: a temporary name, then a rename."""
    tmp = os.path.join(os.path.dirname(path), f".{os.path.basename(path)}.tmp.{os.getpid()}")
    fig.savefig(tmp, dpi=130, format="png")
    os.replace(tmp, path)
    plt.close(fig)


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return math.nan


def probe_mean_angle(series_path):
    """Time and probe-mean theta over the rows where every probe measured an angle."""
    t, theta, _ = probe_mean_series(series_path)
    return t, theta


def probe_mean_series(series_path):
    """Time, probe-mean theta and probe-mean contact height (None without contact_y columns)
    over the rows where every probe measured an angle."""
    with open(series_path) as f:
        rows = [line for line in f if not line.startswith("#")]
    if len(rows) < 2:
        return None, None, None
    data = np.genfromtxt(rows, delimiter=",", names=True)
    probes = [n[len("theta_"):] for n in data.dtype.names if n.startswith("theta_")]
    if not probes:
        return None, None, None
    ok = np.ones(len(data), dtype=bool)
    for p in probes:
        ok &= np.isfinite(data["theta_" + p])
        if "fit_points_" + p in data.dtype.names:
            ok &= data["fit_points_" + p] > 0
    theta = np.mean([data["theta_" + p] for p in probes], axis=0)
    height = None
    if all("contact_y_" + p in data.dtype.names for p in probes):
        height = np.mean([data["contact_y_" + p] for p in probes], axis=0)[ok]
    return data["time"][ok], theta[ok], height


def lattice_spacing(out, run):
    """L0 of a run, from the resolved parameters its run.toml records (None if unreadable)."""
    try:
        import tomllib
        with open(os.path.join(out, "runs", run, "run.toml"), "rb") as f:
            parameters = tomllib.loads(tomllib.load(f)["run"]["parameters"])
        return float(parameters["discretisation"]["spacing"])
    except (ImportError, OSError, KeyError, ValueError):
        return None


def theta_vs_travel(out, runs, figures):
    """The angle while the line moves, against its travel along the wall in spacings: the
    stick-slip over the solid lattice shows as an oscillation of period one spacing."""
    fig, ax = plt.subplots(figsize=(8, 4.5))
    drawn = 0
    speeds = sorted({number(r["substrate_speed"]) for r in runs if r.get("rest", "0") == "0"})
    for r in runs:
        if r.get("rest", "0") == "1" or not math.isfinite(number(r.get("window_end", "nan"))):
            continue
        # Red advancing, blue receding, darker the faster.
        shade = 0.35 + 0.6 * speeds.index(number(r["substrate_speed"])) / max(1, len(speeds) - 1)
        colour = (plt.cm.Reds if r["direction"] == "advancing" else plt.cm.Blues)(shade)
        spacing = lattice_spacing(out, r["run"])
        t, theta, y = probe_mean_series(os.path.join(out, "runs", r["run"], "series.csv"))
        if spacing is None or t is None or y is None or len(t) == 0:
            continue
        moving = t <= number(r["window_end"])
        travel = np.abs(y[moving] - y[moving][0]) / spacing
        style = "-" if r["interfacial"] == "1" else "--"
        ax.plot(travel, theta[moving], style, color=colour, lw=0.8, label=r["run"])
        drawn += 1
    if not drawn:
        plt.close(fig)
        return
    ax.set_xlabel("contact-line travel along the wall / L0")
    ax.set_ylabel("probe-mean angle (deg)")
    ax.set_title("moving phase; red advancing, blue receding, darker faster; "
                 "solid: with eta*, dashed: without", fontsize=9)
    ax.grid(alpha=0.3)
    if drawn <= 16:
        ax.legend(fontsize=6, ncol=2)
    fig.tight_layout()
    save(fig, os.path.join(figures, "theta_vs_travel.png"))


def theta_d(r):
    """theta_d with the rest branch's drift over its window removed, as the fit takes it."""
    creep = number(r.get("theta_d_creep", "0"))
    return number(r["theta_d_mean"]) - (creep if math.isfinite(creep) else 0.0)


def theta_vs_time(out, runs, figures):
    fig, ax = plt.subplots(figsize=(7, 4.5))
    drawn = 0
    for r in runs:
        t, theta = probe_mean_angle(os.path.join(out, "runs", r["run"], "series.csv"))
        if t is None or len(t) == 0:
            continue
        style = "-" if r["interfacial"] == "1" else "--"
        ax.plot(t * 1e3, theta, style, lw=0.8, label=r["run"])
        drawn += 1
    ax.set_xlabel("t (ms)")
    ax.set_ylabel("contact angle (deg)")
    ax.set_title("probe-mean angle; solid: with eta*, dashed: without")
    if drawn and drawn <= 16:
        ax.legend(fontsize=6, ncol=2)
    fig.tight_layout()
    save(fig, os.path.join(figures, "theta_vs_time.png"))


def theta_vs_ca(runs, figures):
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for direction, marker in (("advancing", "^"), ("receding", "v")):
        for interfacial, fill in (("1", "full"), ("0", "none")):
            sel = [r for r in runs if r["direction"] == direction and r["interfacial"] == interfacial
                   and r.get("rest", "0") == "0" and number(r["ca"]) > 0]
            if not sel:
                continue
            ca = [number(r["ca"]) for r in sel]
            th = [theta_d(r) for r in sel]
            err = [number(r["theta_d_err"]) for r in sel]
            label = f"{direction}, {'with' if interfacial == '1' else 'without'} eta*"
            ax.errorbar(ca, th, yerr=err, fmt=marker, fillstyle=fill, capsize=2, label=label)
    ax.set_xscale("log")
    ax.set_xlabel("Ca = mu v / sigma")
    ax.set_ylabel("dynamic angle theta_d, rest drift removed (deg)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    save(fig, os.path.join(figures, "theta_vs_ca.png"))


def fit_figure(runs, fits, direction, figures):
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for interfacial, marker in (("1", "o"), ("0", "s")):
        fit = next((f for f in fits if f["direction"] == direction
                    and f["interfacial"] == interfacial), None)
        if fit is None:
            continue
        theta_s = math.radians(number(fit["theta_s"]))
        sel = [r for r in runs if r["direction"] == direction and r["interfacial"] == interfacial
               and r.get("rest", "0") == "0" and r["steady"] == "1"]
        ca = np.array([number(r["ca"]) for r in sel])
        # Signed as the fit: cos theta_s - cos theta_d advancing, its negative receding; points on
        # the wrong side of theta_s (y <= 0) are drawn at the axis' bottom as crosses.
        sign = 1 if direction == "advancing" else -1
        y = np.array([sign * (math.cos(theta_s) - math.cos(math.radians(theta_d(r))))
                      for r in sel])
        keep = (ca > 0) & (y > 0) & np.isfinite(ca) & np.isfinite(y)
        word = "with" if interfacial == "1" else "without"
        if keep.any():
            ax.plot(ca[keep], y[keep], marker, fillstyle="none", label=f"{word} eta*")
        wrong = (ca > 0) & np.isfinite(y) & (y <= 0)
        if wrong.any() and keep.any():
            ax.plot(ca[wrong], np.full(wrong.sum(), y[keep].min() / 3), "x",
                    label=f"{word} eta*: wrong side of theta_s, left out")
        A, B = number(fit["A"]), number(fit["B"])
        if keep.sum() >= 2 and math.isfinite(A) and math.isfinite(B):
            xs = np.geomspace(ca[keep].min(), ca[keep].max(), 50)
            ax.plot(xs, A * xs ** B, "-" if interfacial == "1" else "--",
                    label=f"A = {A:.3g}, B = {B:.3f} +- {number(fit['B_err']):.3f} ({word})")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("Ca")
    ax.set_ylabel("cos theta_s - cos theta_d" if direction == "advancing"
                  else "cos theta_d - cos theta_s")
    ax.set_title(direction)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=8)
    fig.tight_layout()
    save(fig, os.path.join(figures, f"fit_{direction}.png"))


def tube_snapshot(out, runs, figures):
    """The last snapshot of the slowest advancing run (or any run with snapshots), drawn as
    discs of the lattice spacing, whole and zoomed into the left wall's contact line and its
    corner with the substrate (scripts/render_particles.py), coloured by kind and pressure."""
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import render_particles
    from capsph_snapshot import read_state, snapshot_files

    candidates = sorted(runs, key=lambda r: (r["quasi_static"], r["direction"] != "advancing",
                                             number(r["substrate_speed"])))
    for r in candidates:
        snaps = snapshot_files(os.path.join(out, "runs", r["run"]))
        if not snaps:
            continue
        s = read_state(snaps[-1])
        x, y, kind = s["x"], s["y"], s["kind"]
        spacing = render_particles.spacing_of(s["parameters"])
        fluid = kind == 0
        # The left wall face is the fluid's leftmost extent; the contact line its highest point
        # there; the corner its lowest.
        x_face = x[fluid].min() - 0.5 * spacing
        near = fluid & (x < x_face + 3 * spacing)
        top, bottom = y[near].max(), y[near].min()
        half = 8 * spacing
        windows = [(x_face - 4 * spacing, x_face + 2 * half - 4 * spacing, top - half, top + half),
                   (x_face - 4 * spacing, x_face + 2 * half - 4 * spacing, bottom - half,
                    bottom + half)]
        render_particles.draw(snaps[-1], os.path.join(figures, "tube_snapshot.png"), windows,
                              ("kind", "p"), title=f"{r['run']}: the last snapshot")
        return


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    figures = os.path.join(out, "figures")
    os.makedirs(figures, exist_ok=True)
    runs = read_csv(os.path.join(out, "study.csv"))
    fits = read_csv(os.path.join(out, "fits.csv"))
    theta_vs_time(out, runs, figures)
    theta_vs_travel(out, runs, figures)
    theta_vs_ca(runs, figures)
    for direction in ("advancing", "receding"):
        fit_figure(runs, fits, direction, figures)
    tube_snapshot(out, runs, figures)
    print("figures written to", figures)


if __name__ == "__main__":
    main()
