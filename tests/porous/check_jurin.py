#!/usr/bin/python3
"""Jurin's law in a 2D slot, end to end (cases/jurin_slot.toml, docs/porous.md).

    check_jurin.py CAPSPH WORK_DIR [--ratio 0.2337] [--set KEY=VALUE ...]

The capillary depression of a non-wetting slot, 120 degrees (above 90 the sessile drops show
one static angle, no hysteresis: docs/sessile.md), w = 12 L0, on the case's wall (the tube's:
extrapolated, free slip, the Monaghan-Kajtar guard; docs/walls.md), at the CI's cost:
g = 400 m/s^2 (a depression of 6 L0; the case file's g = 100 is the documented run,
docs/porous.md) and 28 ms of a damped approach, whose end is extrapolated by fitting
a + b exp(-t/tau) from 4 ms on.
The reference angle is measured alongside, as the sessile calibration measures it: the advancing
drop of cases/sessile_drop.toml at the same liquid-solid ratio and wall option (the --set
arguments go to both runs), 12 ms, the mean of its two [[contact_angle]] probes over the last
2 ms (on this wall the calibration's 119.8 degrees is steady to 0.5 degrees over 3 ms,
docs/sessile.md). Another wall option: its --set (e.g. boundary.model=dynamic) and its
120-degree ratio (--ratio). Checks:
- the settled depression h matches h = 2 sigma cos(theta) / (rho g w) within 5 % (the issue's
  bound; +-1 degree of angle at 120 is +-3 % of cos theta);
- the fit is an approach to rest: tau under half the window, and the last row within 5 % of h,
  so the extrapolation adds little (a run that diverged or never moved fails).
The slot's own contact-angle probes are printed, not checked: at this g the Bond number
rho g w^2 / sigma is 2, gravity flattens the meniscus, and their quadratic fit 2h-4h from the
plate reads 116.7 degrees against the sessile drop's 121.3 (the case's g = 100 reads 122.3).
"""
import argparse
import math
import os
import subprocess
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import porous_study as ps  # noqa: E402

SOURCE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
G, W = 400.0, 6e-4


def start(capsph, scene, out, sets):
    """Starts one capsph run on one thread (the two runs share the two cores)."""
    cmd = [capsph, "run", os.path.join(SOURCE, "cases", scene), "--out", out, "--quiet",
           "--threads", "1"]
    for s in sets:
        cmd += ["--set", s]
    return subprocess.Popen(cmd, stdout=subprocess.DEVNULL), out


def finish(started):
    process, out = started
    if process.wait() != 0:
        raise SystemExit(f"capsph exited {process.returncode} for {out}")
    return ps.series(os.path.join(out, "series.csv"))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("capsph")
    ap.add_argument("work")
    ap.add_argument("--ratio", type=float, default=0.2337,
                    help="s_ls/s_ll for 120 degrees on the wall option (extrapolated: 0.2337)")
    ap.add_argument("--set", action="append", default=[],
                    help="override for both runs (both case files default to the tube's wall)")
    args = ap.parse_args()
    os.makedirs(args.work, exist_ok=True)
    strength = f"pair_force.strength[1].s={args.ratio * ps.S_LL!r}"

    sessile = start(args.capsph, "sessile_drop.toml", os.path.join(args.work, "sessile"),
                    [strength, "time.end=0.012", "output.snapshot_interval=0.012"] + args.set)
    slot = start(args.capsph, "jurin_slot.toml", os.path.join(args.work, "slot"),
                 [strength, f"physics.gravity=[0.0, {-G!r}]", "time.relax_damping=1600.0",
                  "time.relax_time=0.026", "time.end=0.028", "output.snapshot_interval=0.028"] +
                 args.set)
    drop = finish(sessile)
    t = drop["time"]
    theta_cal = 0.5 * (ps.mean_over(t, drop["theta_left"], t[-1] - 2e-3, t[-1]) +
                       ps.mean_over(t, drop["theta_right"], t[-1] - 2e-3, t[-1]))
    print(f"sessile angle at s_ls/s_ll = {args.ratio}: {theta_cal:.2f} degrees")

    s = finish(slot)
    t = s["time"]
    rise = ps.jurin_rise(s)
    h, tau, rms = ps.settled_value(t, rise, 4e-3, t[-1])
    law = 2 * ps.SIGMA * math.cos(math.radians(theta_cal)) / (ps.RHO * G * W)
    theta = 0.5 * (ps.mean_over(t, s["theta_left"], t[-1] - 2e-3, t[-1]) +
                   ps.mean_over(t, s["theta_right"], t[-1] - 2e-3, t[-1]))
    print(f"settled depression {h * 1e3:.4f} mm (tau {tau * 1e3:.2f} ms, fit rms "
          f"{rms * 1e3:.4f} mm, last row {rise[-1] * 1e3:.4f} mm), Jurin {law * 1e3:.4f} mm: "
          f"{100 * (h / law - 1):+.2f} %; slot probes {theta:.2f} degrees")
    failures = []
    if abs(h / law - 1) > 0.05:
        failures.append("more than 5 % from Jurin's law")
    if not (tau < (t[-1] - 4e-3) / 2) or abs(rise[-1] / h - 1) > 0.05:
        failures.append("not an approach to rest")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
