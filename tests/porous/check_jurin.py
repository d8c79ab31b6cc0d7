#!/usr/bin/python3
"""Jurin's law in a 2D slot, end to end (cases/jurin_slot.toml, docs/porous.md).

    check_jurin.py CAPSPH WORK_DIR [--set KEY=VALUE ...]

The capillary depression of a non-wetting slot, 120 degrees (the sessile drops show one static
angle there, no hysteresis: docs/sessile.md), w = 12 L0, at the CI's cost: g = 400 m/s^2 (a
depression of 6 L0; the case file's g = 100 is the documented run, docs/porous.md) and 20 ms
of a damped approach, whose end is extrapolated by fitting a + b exp(-t/tau) from 4 ms on.
First the angle: `capsph calibrate --contact-angle` runs the advancing sessile drop of
cases/sessile_drop.toml at the case's liquid-solid ratio on the same wall option (the --set
arguments go to both runs), so the reference follows the wall physics of the build. Checks:
- the settled depression h matches h = 2 sigma cos(theta_cal) / (rho g w) within 5 % (the
  issue's bound; +-1 degree of calibration at 120 is +-3 % of cos theta; measured -3.7 % after
  14 ms on the Monaghan-Kajtar wall, calibrated 120.1 degrees);
- the fit is an approach to rest: tau (7 ms measured) under half the window, and the last row
  within 5 % of h, so the extrapolation adds little (a run that diverged or never moved fails);
- the slot's own contact-angle probes read theta_cal within 4 degrees (measured 117.7 against
  120: their window of 2h-4h sees the meniscus bend near the wall).
"""
import math
import os
import re
import subprocess
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import porous_study as ps  # noqa: E402

SOURCE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
RATIO = 0.265  # s_ls/s_ll for 120 degrees on the Monaghan-Kajtar wall (docs/sessile.md)
G, W = 400.0, 6e-4


def main():
    capsph, work = sys.argv[1], sys.argv[2]
    extra = sys.argv[3:]
    os.makedirs(work, exist_ok=True)
    threads = ["--threads", "2"]

    cal_file = os.path.join(work, "theta.toml")
    cmd = [capsph, "calibrate", os.path.join(SOURCE, "cases", "sessile_drop.toml"),
           "--contact-angle", "--ratios", str(RATIO), str(RATIO + 0.01), "--out", cal_file,
           "--force"] + threads + extra
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    with open(cal_file) as f:
        theta_cal = float(re.search(r"theta_advancing = ([-0-9.eE+]+)", f.read()).group(1))
    print(f"calibrated angle at s_ls/s_ll = {RATIO}: {theta_cal:.2f} degrees")

    out = os.path.join(work, "slot")
    sets = [f"pair_force.strength[1].s={RATIO * ps.S_LL!r}", f"physics.gravity=[0.0, {-G!r}]",
            "time.relax_damping=1600.0", "time.relax_time=0.018", "time.end=0.02",
            "output.snapshot_interval=0.02"]
    cmd = [capsph, "run", os.path.join(SOURCE, "cases", "jurin_slot.toml"), "--out", out,
           "--quiet"] + threads
    for s in sets:
        cmd += ["--set", s]
    subprocess.run(cmd + extra, check=True, stdout=subprocess.DEVNULL)

    s = ps.series(os.path.join(out, "series.csv"))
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
    if abs(theta - theta_cal) > 4:
        failures.append("the slot's contact angle differs from the calibration by over 4 degrees")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
