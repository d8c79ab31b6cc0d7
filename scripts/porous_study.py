#!/usr/bin/python3
"""Runs and analyses the capillary cases of docs/porous.md: Jurin rise, Lucas-Washburn imbibition
and the grain pack, for each wall option.

    /usr/bin/python3 scripts/porous_study.py jurin    [--walls ext_tube,ext,dyn] [--out DIR]
        [--angles 65,120] [--set time.end=0.06]
    /usr/bin/python3 scripts/porous_study.py washburn [--walls ext,ext_ns,dyn]
    /usr/bin/python3 scripts/porous_study.py pack     [--walls ext]
        [--jobs 2] [--capsph build/capsph] [--analyse-only]

Each variant runs once (`capsph run`, one OpenMP thread, `nice`, `--jobs` at a time) into
OUT/<case>/<variant>; a variant whose run.toml exists is not run again. The tables (CSV and
Markdown) and figures go to OUT/<case>/. Jurin runs both branches below 90 degrees: advancing
from the reservoir's level (the case file) and receding from a slot filled 1.3 Jurin heights
over it (OUT/jurin/<variant>.toml, the case file plus that block); jurin_bracket.md pairs them.
A wall option is an entry of WALLS below: the overrides that select it and the liquid-solid
strength ratios its sessile calibration gives for its angles, with the angles measured at those
ratios. A new wall treatment is one more entry.

Over 400 lines: the three studies share the wall table, the runner and the readers below.
"""
import argparse
import io
import math
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

import numpy as np

S_LL = 3.72e-2  # N/m, the cases' liquid-liquid strength
SIGMA = 0.073   # N/m it gives (docs/capillary.md: 0.0733 +- 0.0005 measured)
RHO = 1000.0
L0 = 5e-5

# Wall options (docs/walls.md): overrides of the case files' wall (the tube's: extrapolated, free
# slip, the Monaghan-Kajtar guard, smooth eta*), and {angle: (s_ls/s_ll, advancing angle of a
# sessile drop at that ratio in degrees)}: the extrapolated wall's from `capsph calibrate`
# (docs/sessile.md, mean of both contact lines), the others' from cases/sessile_drop.toml runs
# on the option (docs/porous.md).
WALLS = {
    "ext": {"label": "extrapolated, free slip, guard, smooth eta* (the tube's)", "set": [],
            "angles": {45: (0.7643, 44.2), 65: (0.6717, 66.2), 120: (0.2337, 119.8)}},
    # The same wall at the strength the capillary tube's meniscus needs for 65 degrees
    # (cases/tube_quick.toml, docs/tube.md): the slot's meniscus wets as the tube's does, the
    # sessile drop's 0.6717 wets both at 70.6 degrees (docs/porous.md). The Jurin case's own.
    "ext_tube": {"label": "extrapolated, the tube's 65-degree strength (jurin_slot.toml)",
                 "set": [], "angles": {65: (0.7137, 65.0), 120: (0.2337, 119.8)}},
    "ext_ns": {"label": "extrapolated, Morris no-slip, guard",
               "set": ["boundary.viscous=no_slip", "interfacial_viscosity.enabled=false"],
               "angles": {45: (0.7643, 44.2), 65: (0.6717, 66.2), 120: (0.2337, 119.8)}},
    "dyn": {"label": "dynamic, Morris no-slip",
            "set": ["boundary.model=dynamic", "boundary.viscous=no_slip",
                    "repulsive_wall.enabled=false", "interfacial_viscosity.enabled=false"],
            "angles": {51: (0.8, 51.2), 65: (0.697, 65.7), 120: (0.233, 119.6)}},
    "rep": {"label": "repulsive (Monaghan-Kajtar of range h), free slip",
            "set": ["boundary.model=repulsive", "repulsive_wall.range=0.0",
                    "interfacial_viscosity.enabled=false"],
            "angles": {65: (0.784, 65.0), 120: (0.265, 120.0)}},
}


def series(path):
    """The columns of a series.csv (comment lines skipped)."""
    with open(path) as f:
        lines = [line for line in f if not line.startswith("#")]
    names = lines[0].strip().split(",")
    data = np.loadtxt(io.StringIO("".join(lines[1:])), delimiter=",", ndmin=2)
    return {n: data[:, k] for k, n in enumerate(names)}


def run_record(run_dir):
    """steps, particles and wall_time of a finished run (run.toml's [summary] lines)."""
    out = {}
    with open(os.path.join(run_dir, "run.toml")) as f:
        for line in f:
            for key in ("steps", "particles", "wall_time"):
                if line.startswith(key + " ="):
                    out[key] = float(line.split("=")[1])
    return out


def slot_overrides(w):
    """Moves the right plate and the slot probes to width w (m); the left plate stays at x = 0."""
    return [f"block.wet_right.min[0]={w!r}", f"block.wet_right.max[0]={w + 3e-4!r}",
            f"block.dry_right.min[0]={w + 3e-4!r}", f"block.dry_right.max[0]={w + 6e-4!r}",
            f"liquid_region.slot.max[0]={w!r}", f"liquid_region.slot_band.max[0]={w!r}",
            f"contact_angle.right.wall_point[0]={w!r}"]


def strength_override(wall, angle, material_index=1):
    ratio = WALLS[wall]["angles"][angle][0]
    return [f"pair_force.strength[{material_index}].s={ratio * S_LL!r}"]


def run_all(variants, capsph, jobs):
    def one(v):
        name, scene, out, sets = v
        if os.path.exists(os.path.join(out, "run.toml")):
            return name, 0
        cmd = ["nice", "-n", "15", capsph, "run", scene, "--out", out, "--quiet"]
        for s in sets:
            cmd += ["--set", s]
        env = dict(os.environ, OMP_NUM_THREADS="1")
        print("running", name, flush=True)
        return name, subprocess.run(cmd, env=env, stdout=subprocess.DEVNULL).returncode

    with ThreadPoolExecutor(max_workers=jobs) as pool:
        for name, rc in pool.map(one, variants):
            if rc != 0:
                print(f"{name}: capsph exited {rc}", file=sys.stderr)


def mean_over(t, x, t0, t1):
    m = (t >= t0) & (t <= t1)
    return float(np.mean(x[m]))


def slope_over(t, x, t0, t1):
    m = (t >= t0) & (t <= t1)
    return float(np.polyfit(t[m], x[m], 1)[0])


# ---- Jurin --------------------------------------------------------------------------------


def jurin_rise(s):
    """Rise of the slot's mean level over the reservoir's (m) at every row. Both probes start at
    the same height y_lo and count rest areas (mass / rho0), so front_slot - front_reservoir is
    the mass the walls hold above the reservoir's level over rho0 w: the pressure at y_lo,
    rho0 g (front_reservoir - y_lo), acts on the slot's width w, and the column's force balance
    gives front_slot - front_reservoir = 2 sigma cos(theta) / (rho0 g w) (docs/porous.md)."""
    return s["front_slot"] - s["front_reservoir"]


def settled_value(t, x, t0, t1):
    """x(t) on [t0, t1] fitted by a + b exp(-t / tau) (an overdamped approach to rest): returns
    (a, tau, rms residual); tau by a scan, a and b by linear least squares."""
    m = (t >= t0) & (t <= t1)
    tt, xx = t[m] - t0, x[m]
    best = None
    for tau in np.geomspace(2e-4, 0.2, 400):
        basis = np.vstack([np.ones_like(tt), np.exp(-tt / tau)]).T
        coef, *_ = np.linalg.lstsq(basis, xx, rcond=None)
        rms = float(np.sqrt(np.mean((basis @ coef - xx) ** 2)))
        if best is None or rms < best[2]:
            best = (float(coef[0]), float(tau), rms)
    return best


def jurin_law(wall, angle, w, g=100.0):
    """Jurin's rise (m) at the option's calibrated angle for the slot width w."""
    theta = WALLS[wall]["angles"][angle][1]
    return 2 * SIGMA * math.cos(math.radians(theta)) / (RHO * g * w)


def receding_scene(root, name, w, top):
    """cases/jurin_slot.toml with the slot filled to `top` (m): the column starts above its
    rest height and drains to it, so its contact line recedes (docs/porous.md). Written to
    ROOT/NAME.toml and returned."""
    with open("cases/jurin_slot.toml") as f:
        text = f.read()
    text += (f"\n# Receding start (scripts/porous_study.py): the slot filled to {top:.4g} m.\n"
             f"[[block]]\nname = \"slot_column\"\nmaterial = \"liquid\"\n"
             f"min = [0.0, {RESERVOIR_TOP!r}]\nmax = [{w!r}, {top!r}]\naround_solids = true\n")
    path = os.path.join(root, name + ".toml")
    with open(path, "w") as f:
        f.write(text)
    return path


RESERVOIR_TOP = 1.2e-3  # jurin_slot.toml's block.liquid.max[1] (the 65-degree reservoir)
RECEDING_START = 1.3    # the receding column starts 1.3 Jurin heights over the reservoir


def jurin(args):
    root = os.path.join(args.out, "jurin")
    variants = []
    # Below 90 degrees both branches (advancing from the reservoir's level, receding from
    # above); above 90 the depression from the reservoir's level only. Advancing runs first.
    for branch in ("adv", "rec"):
        for wall in args.walls:
            for angle in (a for a in args.angles if a in WALLS[wall]["angles"] and
                          (branch == "adv" or a < 90)):
                for w in (6e-4, 1.2e-3):
                    sets = (WALLS[wall]["set"] + strength_override(wall, angle) +
                            slot_overrides(w) + args.set)
                    name = f"{wall}_{angle}_w{round(w / L0)}" + ("_rec" if branch == "rec" else "")
                    scene = "cases/jurin_slot.toml"
                    if angle == 120:
                        sets.append("block.liquid.max[1]=1.8e-3")  # room for the depression
                    if branch == "rec" and not args.analyse_only:
                        top = RESERVOIR_TOP + RECEDING_START * jurin_law(wall, angle, w)
                        scene = receding_scene(root, name, w, top)
                    variants.append((name, scene, os.path.join(root, name), sets))
    if not args.analyse_only:
        run_all(variants, args.capsph, args.jobs)
    rows = []
    curves = []
    for name, _, out, _ in variants:
        branch = "rec" if name.endswith("_rec") else "adv"
        wall, angle, wtag = name.removesuffix("_rec").rsplit("_", 2)
        angle, w = int(angle), int(wtag[1:]) * L0
        if not os.path.exists(os.path.join(out, "run.toml")):
            continue
        s = series(os.path.join(out, "series.csv"))
        t = s["time"]
        rise = jurin_rise(s)
        end = t[-1]
        h_end = mean_over(t, rise, end - 2e-3, end)
        h_inf, tau, rms = settled_value(t, rise, 0.25 * end, end)
        g = 100.0
        theta_cal = WALLS[wall]["angles"][angle][1]
        h_cal = jurin_law(wall, angle, w, g)
        # The angle the column's weight implies: cos = rho g w h / (2 sigma).
        theta_eff = math.degrees(math.acos(max(-1, min(1, RHO * g * w * h_end / (2 * SIGMA)))))
        theta = 0.5 * (mean_over(t, s["theta_left"], end - 2e-3, end) +
                       mean_over(t, s["theta_right"], end - 2e-3, end))
        # Jurin with the meniscus' own angle (the slot's probes) instead of the sessile drop's.
        h_slot = 2 * SIGMA * math.cos(math.radians(theta)) / (RHO * g * w)
        # The liquid's mass-width in the slot (w_eff / w > 1: denser rows along the walls).
        w_eff = mean_over(t, s["liquid_area_slot_band"], end - 2e-3, end) / 2e-4
        rec = run_record(out)
        rows.append(dict(wall=wall, angle=angle, w_L0=round(w / L0), branch=branch,
                         h_jurin_mm=1e3 * h_cal, h_end_mm=1e3 * h_end,
                         error_pct=100 * (h_end / h_cal - 1),
                         h_settled_mm=1e3 * h_inf, tau_ms=1e3 * tau,
                         settled_error_pct=100 * (h_inf / h_cal - 1), theta_cal=theta_cal,
                         theta_from_weight=theta_eff, theta_slot=theta,
                         error_vs_theta_slot_pct=100 * (h_end / h_slot - 1), w_eff_over_w=w_eff / w,
                         particles=int(rec["particles"]), steps=int(rec["steps"]),
                         wall_s=rec["wall_time"]))
        curves.append((name, t, rise / h_cal))
    write_table(rows, root, "jurin")
    write_table(brackets(rows), root, "jurin_bracket")
    plot_curves(curves, os.path.join(root, "jurin_rise.png"), "t (ms)",
                "rise / Jurin (calibrated theta)")


def brackets(rows):
    """Per wall option and width, the advancing and receding rest heights (the last 2 ms), which
    bracket the equilibrium, and the angles their weights imply: the slot's hysteresis."""
    out = []
    for adv in (r for r in rows if r["branch"] == "adv"):
        rec = [r for r in rows if r["branch"] == "rec" and r["wall"] == adv["wall"] and
               r["angle"] == adv["angle"] and r["w_L0"] == adv["w_L0"]]
        if not rec:
            continue
        rec = rec[0]
        mid = 0.5 * (adv["h_end_mm"] + rec["h_end_mm"])
        w = adv["w_L0"] * L0
        theta_mid = math.degrees(math.acos(RHO * 100.0 * w * 1e-3 * mid / (2 * SIGMA)))
        out.append(dict(wall=adv["wall"], angle=adv["angle"], w_L0=adv["w_L0"],
                        h_jurin_mm=adv["h_jurin_mm"], h_adv_mm=adv["h_end_mm"],
                        h_rec_mm=rec["h_end_mm"],
                        midpoint_error_pct=100 * (mid / adv["h_jurin_mm"] - 1),
                        theta_adv=adv["theta_from_weight"], theta_rec=rec["theta_from_weight"],
                        hysteresis_deg=adv["theta_from_weight"] - rec["theta_from_weight"],
                        theta_midpoint=theta_mid, theta_cal=adv["theta_cal"],
                        theta_slot_adv=adv["theta_slot"], theta_slot_rec=rec["theta_slot"]))
    return out


# ---- Lucas-Washburn -----------------------------------------------------------------------


def run_per_wall(args, case, scene, angle_of):
    """One run of `scene` per wall option, at the angle angle_of(wall) (a key of its
    calibration): (root, variants)."""
    root = os.path.join(args.out, case)
    variants = [(wall, scene, os.path.join(root, wall),
                 WALLS[wall]["set"] + strength_override(wall, angle_of(wall)))
                for wall in args.walls]
    if not args.analyse_only:
        run_all(variants, args.capsph, args.jobs)
    return root, variants


def washburn(args):
    root, variants = run_per_wall(args, "washburn", "cases/washburn_slot.toml", lambda wall: 65)
    w = 6e-4
    rows, curves = [], []
    mu = 0.1
    for wall, _, out, _ in variants:
        if not os.path.exists(os.path.join(out, "run.toml")):
            continue
        s = series(os.path.join(out, "series.csv"))
        t = s["time"]
        w_eff = s["liquid_area_slot_band"] / 2e-4
        length = s["liquid_area_slot"] / w_eff  # the column from the plates' lower end
        # The fit window: after the start-up (2 ms) until the front is 8 L0 below the plates' top
        # (washburn_slot.toml: 2 mm of plate above their lower end).
        top = 2.0e-3 - 8 * L0
        t1 = t[np.argmax(length > top)] if np.any(length > top) else t[-1]
        t0 = 2e-3
        m = (t >= t0) & (t <= t1)
        slope, intercept = np.polyfit(t[m], length[m] ** 2, 1)
        # With a constant entrance resistance, equivalent to a length l_e of the slot added to
        # the column: l^2 + 2 l_e l = S t + c (linear in S, c and l_e).
        basis = np.vstack([t[m], np.ones(m.sum()), -2 * length[m]]).T
        (slope_e, _, l_e), *_ = np.linalg.lstsq(basis, length[m] ** 2, rcond=None)
        theta_cal = WALLS[wall]["angles"][65][1]
        theta = 0.5 * (s["theta_left"][m].mean() + s["theta_right"][m].mean())
        law = SIGMA * w * math.cos(math.radians(theta_cal)) / (3 * mu)
        law_measured = SIGMA * w * math.cos(math.radians(theta)) / (3 * mu)
        residual = length[m] ** 2 - (slope * t[m] + intercept)
        # What is left for the walls: the slope with the entrance and the measured angle over
        # the law is 1 + 6 b / w for a slip length b on both plates.
        slip = (slope_e / law_measured - 1) * w / 6
        rec = run_record(out)
        rows.append(dict(wall=wall, slope_mm2_per_s=1e6 * slope, law_mm2_per_s=1e6 * law,
                         ratio=slope / law, theta_slot=theta, ratio_with_theta_slot=slope / law_measured,
                         slope_with_entrance_mm2_per_s=1e6 * slope_e, entrance_L0=l_e / L0,
                         ratio_with_entrance_and_theta_slot=slope_e / law_measured,
                         slip_length_L0=slip / L0,
                         window_ms=f"{1e3 * t0:.1f}-{1e3 * t1:.1f}",
                         l_mm=f"{1e3 * length[m][0]:.3f}-{1e3 * length[m][-1]:.3f}",
                         fit_rms_pct=100 * float(np.sqrt(np.mean(residual**2))) / float(np.mean(length[m] ** 2)),
                         particles=int(rec["particles"]), steps=int(rec["steps"]), wall_s=rec["wall_time"]))
        curves.append((wall, t, (length**2 - length[0] ** 2) / law))
    write_table(rows, root, "washburn")
    plot_curves(curves, os.path.join(root, "washburn_l2.png"), "t (ms)",
                "(l^2 - l0^2) / (sigma w cos theta_cal / 3 mu)  (s)", diagonal=True)


# ---- Grain pack ---------------------------------------------------------------------------


def pack(args):
    # Each option at its wettest calibrated angle (the pack's front stalls at 65 degrees).
    root, variants = run_per_wall(args, "pack", "cases/grain_pack.toml",
                                  lambda wall: min(WALLS[wall]["angles"]))
    rows, curves = [], []
    for wall, _, out, _ in variants:
        if not os.path.exists(os.path.join(out, "run.toml")):
            continue
        s = series(os.path.join(out, "series.csv"))
        t = s["time"]
        sat = s["saturation_pack"]
        rec = run_record(out)
        # nan past the run's end (an interrupted run keeps its record and can be continued).
        times = {f"S_at_{ms}ms": float(np.interp(ms * 1e-3, t, sat)) if ms * 1e-3 <= t[-1]
                 else math.nan for ms in (2.5, 5, 7.5, 10, 15)}
        rows.append(dict(wall=wall, **times, t_end_ms=1e3 * t[-1], particles=int(rec["particles"]),
                         steps=int(rec["steps"]), wall_s=rec["wall_time"]))
        curves.append((wall, t, sat))
    write_table(rows, root, "pack")
    plot_curves(curves, os.path.join(root, "pack_saturation.png"), "t (ms)",
                "saturation of the pack (liquid / pore area)")


# ---- Output -------------------------------------------------------------------------------


def write_table(rows, root, name):
    if not rows:
        print(f"{name}: no finished runs under {root}")
        return
    keys = list(rows[0].keys())
    fmt = lambda v: f"{v:.4g}" if isinstance(v, float) else str(v)  # noqa: E731
    with open(os.path.join(root, name + ".csv"), "w") as f:
        f.write(",".join(keys) + "\n")
        for r in rows:
            f.write(",".join(fmt(r[k]) for k in keys) + "\n")
    md = "| " + " | ".join(keys) + " |\n|" + "---|" * len(keys) + "\n"
    md += "".join("| " + " | ".join(fmt(r[k]) for k in keys) + " |\n" for r in rows)
    with open(os.path.join(root, name + ".md"), "w") as f:
        f.write(md)
    print(md)


def plot_curves(curves, path, xlabel, ylabel, diagonal=False):
    if not curves:
        return
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    # A Jurin variant's two branches share a colour; the receding one is dashed.
    bases = sorted({name.removesuffix("_rec") for name, _, _ in curves})
    colours = plt.get_cmap("tab10" if len(bases) <= 10 else "tab20")
    for name, t, y in curves:
        ax.plot(1e3 * t, y, label=name, color=colours(bases.index(name.removesuffix("_rec"))),
                ls="--" if name.endswith("_rec") else "-")
    if diagonal:
        tmax = max(t[-1] for _, t, _ in curves)
        ax.plot([0, 1e3 * tmax], [0, tmax], "k--", lw=1, label="Lucas-Washburn")
    else:
        ax.axhline(1.0, color="k", lw=0.8, ls="--")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    print("wrote", path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("case", choices=["jurin", "washburn", "pack"])
    ap.add_argument("--walls", default=None, help="comma-separated keys of WALLS")
    ap.add_argument("--out", default="output/porous")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--capsph", default="build/capsph")
    ap.add_argument("--analyse-only", action="store_true")
    ap.add_argument("--set", action="append", default=[],
                    help="jurin: one more scene override for every run (e.g. time.end=0.06)")
    ap.add_argument("--angles", default="65,120", help="jurin: the angles to run (65, 120)")
    args = ap.parse_args()
    default = {"jurin": "ext_tube", "washburn": "ext,ext_ns,dyn", "pack": "ext"}[args.case]
    args.walls = (args.walls or default).split(",")
    args.angles = [int(a) for a in args.angles.split(",")]
    for wall in args.walls:
        if wall not in WALLS:
            raise SystemExit(f"unknown wall option '{wall}'; WALLS has {', '.join(WALLS)}")
    os.makedirs(os.path.join(args.out, args.case), exist_ok=True)
    {"jurin": jurin, "washburn": washburn, "pack": pack}[args.case](args)


if __name__ == "__main__":
    main()
