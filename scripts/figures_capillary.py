#!/usr/bin/python3
"""Figures of the capillary drop cases from capsph output directories (docs/capillary.md).

    /usr/bin/python3 scripts/figures_capillary.py [--out DIR] [--sigma 0.073] RUN_DIR...

Each RUN_DIR is a `capsph run --out` directory; its scene name (recorded in every snapshot)
says what it holds:

  square_droplet    square_droplet_shapes.png: the particles at six times, like Figure 2 of
                    Bao et al., with the circle of equal area (radius L/sqrt(pi))
  laplace_drop      laplace.png: interior pressure against 1/R over all the Laplace runs given,
                    with the straight-line fit (slope = measured sigma) and sigma/R
  drop_oscillation  drop_oscillation.png: the deformation (Ixx - Iyy)/(Ixx + Iyy) against time
                    with the inviscid 2D period
  sessile_drop      sessile.png: the contact angle of both probes against time, and the final
                    angle against the requested one (--requested, one angle per sessile run in
                    the order given; scripts/capillary_figures makes such runs)

The interior pressure is measured as analysis/drop_analysis.hpp does: over the core (distance
from the centre below half the radius), the mean EOS pressure, and the total mechanical
pressure from the virial of the SPH pressure forces and the pair forces (Gaussian kernel and the
cosine or spline pair force of the run's resolved parameters), averaged over the snapshots after
the relaxation phase. Uses Debian's python3 with numpy, h5py and matplotlib.
"""
import argparse
import os
import sys
import tomllib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from capsph_snapshot import read_state as read_snapshot, snapshot_files  # noqa: E402


def snapshots(run_dir):
    files = snapshot_files(run_dir)
    if not files:
        sys.exit(f"figures_capillary: no snapshots in {run_dir}")
    return files


def fluid(s):
    return s["kind"] == 0


def pair_force(params, r):
    """F(r)/s of the run's pair-force shape (kernels/forces/pair_force_shapes.hpp)."""
    pf = params["pair_force"]
    hp = pf["range"]
    if pf["shape"] == "cosine":
        return np.where(r <= hp, np.cos(3 * np.pi * r / (2 * hp)), 0.0)

    def psi(q):
        return np.where(q < 0.5, 1 - 6 * q**2 + 6 * q**3, np.where(q < 1, 2 * (1 - q) ** 3, 0.0))

    sp = pf["spline"]
    return sp["repulsion"] * psi(r / (sp["ratio"] * hp)) - sp["attraction"] * psi(r / hp)


def core_pressures(s, params):
    """Mean EOS and total (virial) pressure of the core, the area radius and core density."""
    m = fluid(s)
    x, y, p, rho, mass = s["x"][m], s["y"][m], s["p"][m], s["rho"][m], s["mass"][m]
    cx, cy = np.average(x, weights=mass), np.average(y, weights=mass)
    rho0 = params["material"][0]["density"]
    r0 = np.sqrt(mass.sum() / (np.pi * rho0))
    core = np.hypot(x - cx, y - cy) < 0.5 * r0
    rho_core = rho[core].mean()
    radius = np.sqrt(mass.sum() / (np.pi * rho_core))
    if params["discretisation"]["kernel"] != "gaussian":
        sys.exit("figures_capillary: the virial pressure is coded for the Gaussian kernel only")
    h = params["discretisation"]["spacing"] * params["discretisation"]["h_over_spacing"]
    hp = params["pair_force"]["range"]
    strength = params["pair_force"]["strength"][0]["s"]
    cut = max(3 * h, hp)
    virial = 0.0
    for i in np.flatnonzero(core):
        dx, dy = x[i] - x, y[i] - y
        d = np.hypot(dx, dy)
        near = (d > 0) & (d < cut)
        d = d[near]
        w = np.where(d < 3 * h, np.exp(-((d / h) ** 2)) / (np.pi * h * h), 0.0)
        pij = p[i] / rho[i] ** 2 + p[near] / rho[near] ** 2
        # r.f of the SPH pressure force, grad_i W = -(2/h^2) W r_ij, plus the pair force.
        rf = mass[i] * mass[near] * pij * (2 / h**2) * w * d**2 + strength * pair_force(params, d) * d
        virial += 0.25 * rf.sum()
    area = (mass[core] / rho[core]).sum()
    return p[core].mean(), virial / area, radius, rho_core


def square_droplet_figure(run_dir, out):
    files = snapshots(run_dir)
    times = np.array([read_snapshot(f)["time"] for f in files])
    wanted = [0, 2.5e-4, 5e-4, 1e-3, 2e-3, times[-1]]
    picks = sorted({int(np.argmin(np.abs(times - t))) for t in wanted})
    cols = 3
    rows = (len(picks) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(3.2 * cols, 3.2 * rows + 0.4), squeeze=False)
    for ax in axes.ravel()[len(picks):]:
        ax.axis("off")
    for ax, k in zip(axes.ravel(), picks):
        s = read_snapshot(files[k])
        m = fluid(s)
        L0 = np.sqrt(s["mass"][m][0] / tomllib.loads(s["parameters"])["material"][0]["density"])
        x, y = s["x"][m] * 1e3, s["y"][m] * 1e3
        ax.scatter(x, y, s=1.5, c=s["p"][m], cmap="viridis", linewidths=0)
        area = m.sum() * (L0 * 1e3) ** 2
        th = np.linspace(0, 2 * np.pi, 200)
        R = np.sqrt(area / np.pi)
        ax.plot(x.mean() + R * np.cos(th), y.mean() + R * np.sin(th), "r--", lw=0.7)
        ax.set_aspect("equal")
        ax.set_xlim(-0.7, 0.7)
        ax.set_ylim(-0.7, 0.7)
        ax.set_title(f"t = {s['time'] * 1e3:.2f} ms", fontsize=9)
        ax.set_xlabel("x (mm)", fontsize=8)
        ax.set_ylabel("y (mm)", fontsize=8)
        ax.tick_params(labelsize=7)
    fig.suptitle("square droplet: particles coloured by EOS pressure; dashed: circle of equal "
                 "area (L/sqrt(pi) at rest density)", fontsize=9)
    fig.tight_layout()
    path = os.path.join(out, "square_droplet_shapes.png")
    fig.savefig(path, dpi=130)
    print(f"wrote {path}")


def laplace_figure(run_dirs, sigma, out):
    rows = []
    for d in run_dirs:
        files = snapshots(d)
        params = tomllib.loads(read_snapshot(files[0])["parameters"])
        start = params["time"]["relax_time"]
        samples = [core_pressures(s, params) for s in map(read_snapshot, files)
                   if s["time"] > start]
        if not samples:
            sys.exit(f"figures_capillary: no snapshot after the relaxation in {d}")
        rows.append(np.mean(samples, axis=0))
        e, t, r, rho = rows[-1]
        print(f"{d}: R = {r:.4e} m, core density {rho:.2f}, P_total {t:.2f} Pa, P_eos {e:.1f} "
              f"Pa ({len(samples)} snapshots)")
    rows = np.array(rows)
    inv_r = 1 / rows[:, 2]
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    xs = np.linspace(0, inv_r.max() * 1.1, 50)
    for ax, col, label in [(a1, 1, "total (EOS + pair-force virial)"), (a2, 0, "EOS only")]:
        fit = np.polyfit(inv_r, rows[:, col], 1) if len(rows) > 1 else [np.nan, np.nan]
        ax.plot(inv_r * 1e-3, rows[:, col], "o", label="drops")
        ax.plot(xs * 1e-3, np.polyval(fit, xs), "-",
                label=f"fit: slope {fit[0]:.4f} N/m, intercept {fit[1]:.1f} Pa")
        if col == 1:
            ax.plot(xs * 1e-3, sigma * xs, "k--", lw=0.8, label=f"sigma/R, sigma = {sigma} N/m")
        ax.set_xlabel("1/R (1/mm)")
        ax.set_ylabel("interior pressure (Pa)")
        ax.set_title(f"Laplace: {label}", fontsize=10)
        ax.legend(fontsize=8)
        print(f"Laplace fit, {label}: sigma = {fit[0]:.5f} N/m, intercept {fit[1]:.2f} Pa")
    fig.tight_layout()
    path = os.path.join(out, "laplace.png")
    fig.savefig(path, dpi=130)
    print(f"wrote {path}")


def oscillation_figure(run_dir, sigma, out):
    t, d, radius, density = [], [], [], []
    for s in map(read_snapshot, snapshots(run_dir)):
        m = fluid(s)
        x = s["x"][m] - s["x"][m].mean()
        y = s["y"][m] - s["y"][m].mean()
        ixx, iyy = (x * x).sum(), (y * y).sum()
        t.append(s["time"])
        d.append((ixx - iyy) / (ixx + iyy))
        params = tomllib.loads(s["parameters"])
        r0 = np.sqrt(s["mass"][m].sum() / (np.pi * params["material"][0]["density"]))
        rho = s["rho"][m][np.hypot(x, y) < 0.5 * r0].mean()
        density.append(rho)
        radius.append(np.sqrt(s["mass"][m].sum() / (np.pi * rho)))
    t, d = np.array(t), np.array(d)
    R, rho = np.mean(radius), np.mean(density)
    period = 2 * np.pi * np.sqrt(rho * R**3 / (6 * sigma))
    sign = np.signbit(d)
    crossings = [t[k - 1] + (t[k] - t[k - 1]) * d[k - 1] / (d[k - 1] - d[k])
                 for k in range(1, len(d)) if sign[k] != sign[k - 1]]
    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.plot(t * 1e3, d, "-", lw=1.2, label="(Ixx - Iyy)/(Ixx + Iyy)")
    for c in crossings:
        ax.axvline(c * 1e3, color="0.8", lw=0.6)
    if len(crossings) > 2:
        measured = 2 * (crossings[-1] - crossings[1]) / (len(crossings) - 2)
        ax.set_title(f"mode 2: period {measured * 1e3:.3f} ms from crossings 2-{len(crossings)}"
                     f", theory {period * 1e3:.3f} ms (sigma {sigma} N/m, R {R * 1e3:.3f} mm)",
                     fontsize=9)
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlabel("t (ms)")
    ax.set_ylabel("deformation")
    ax.legend(fontsize=8)
    fig.tight_layout()
    path = os.path.join(out, "drop_oscillation.png")
    fig.savefig(path, dpi=130)
    print(f"wrote {path}")


def read_series(run_dir):
    with open(os.path.join(run_dir, "series.csv")) as f:
        lines = [line for line in f if not line.startswith("#")]
    names = lines[0].strip().split(",")
    rows = np.array([[float(v) for v in line.split(",")] for line in lines[1:]])
    return {n: rows[:, k] for k, n in enumerate(names)}


def sessile_figure(run_dirs, requested, out):
    fig, (ax_t, ax_r) = plt.subplots(1, 2, figsize=(10, 4))
    finals = []
    for k, d in enumerate(run_dirs):
        s = read_series(d)
        ok = (s["fit_points_left"] > 0) & (s["fit_points_right"] > 0)
        t = s["time"][ok] * 1e3
        label = f"requested {requested[k]:g}" if k < len(requested) else os.path.basename(d)
        line, = ax_t.plot(t, s["theta_left"][ok], lw=1, label=label)
        ax_t.plot(t, s["theta_right"][ok], lw=1, ls="--", color=line.get_color())
        # The final angle: the mean of both probes over the last 20 % of the run.
        tail = t >= t[-1] - 0.2 * (t[-1] - t[0])
        finals.append(0.5 * (s["theta_left"][ok][tail].mean() + s["theta_right"][ok][tail].mean()))
    ax_t.set_xlabel("t (ms)")
    ax_t.set_ylabel("contact angle (degrees); solid: left, dashed: right")
    ax_t.legend(fontsize=8)
    if requested:
        n = min(len(requested), len(finals))
        ax_r.plot([0, 180], [0, 180], "k-", lw=0.7, label="measured = requested")
        ax_r.fill_between([0, 180], [-3, 177], [3, 183], color="0.85", label="+-3 degrees")
        ax_r.plot(requested[:n], finals[:n], "o", color="C3", label="measured (both probes)")
        for r, f in zip(requested[:n], finals[:n]):
            ax_r.annotate(f"{f:.1f}", (r, f), textcoords="offset points", xytext=(6, -10), fontsize=8)
        lo, hi = min(requested[:n]) - 15, max(requested[:n]) + 15
        ax_r.set_xlim(lo, hi)
        ax_r.set_ylim(lo, hi)
        ax_r.set_xlabel("requested angle (degrees; contact_angle key, calibrated)")
        ax_r.set_ylabel("measured static angle (degrees)")
        ax_r.legend(fontsize=8)
    else:
        ax_r.axis("off")
    fig.suptitle("sessile drops: contact angle measured by the [[contact_angle]] probes", fontsize=10)
    fig.tight_layout()
    path = os.path.join(out, "sessile.png")
    fig.savefig(path, dpi=130)
    print(f"wrote {path}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("runs", nargs="+", help="capsph output directories")
    ap.add_argument("--out", default=".", help="directory for the PNG files (default: .)")
    ap.add_argument("--sigma", type=float, default=0.073,
                    help="surface tension the strength was calibrated for (N/m)")
    ap.add_argument("--requested", default="",
                    help="requested contact angles of the sessile runs, comma-separated, in order")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    by_scene = {}
    for d in args.runs:
        name = read_snapshot(snapshots(d)[0])["scene_name"]
        by_scene.setdefault(name, []).append(d)
    for name, dirs in by_scene.items():
        if name == "square_droplet":
            for d in dirs:
                square_droplet_figure(d, args.out)
        elif name == "laplace_drop":
            laplace_figure(dirs, args.sigma, args.out)
        elif name == "drop_oscillation":
            for d in dirs:
                oscillation_figure(d, args.sigma, args.out)
        elif name == "sessile_drop":
            requested = [float(v) for v in args.requested.split(",") if v.strip()]
            sessile_figure(dirs, requested, args.out)
        else:
            print(f"figures_capillary: skipping {', '.join(dirs)} (scene '{name}')")


if __name__ == "__main__":
    main()
