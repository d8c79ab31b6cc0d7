"""The four reference problems: how each runs capsph for a setting and what it measures.

Each problem's run() runs capsph and returns a dict of row fields (status, cost); measure() then
reads the run's files for the measured value, its scatter and the program version (it is also
what --report-only calls on stored runs). Errors against the reference are filled in later, once
the whole sweep is known. overrides(s, smoke) are the --set values of a setting's (first) run,
and model(run_dir) the resolved parameters its run recorded: the measured table keeps both, so
`capsph choose` can tell when the physics the table describes has changed (docs/tradeoff.md).
"""
import math
import os
import sys
import tomllib

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))  # scripts/
import capsph_snapshot  # noqa: E402

import settings as ts
from runner import program_of, read_run_record, read_series, run_child, status_of

# Statuses whose run produced a measurement.
MEASURED = ("ok", "fit warning", "not steady")


def window_mean(series, probes, t0, t1):
    """Mean over rows in [t0, t1] where every probe measured an angle, the change of the
    least-squares trend across the window (how far from steady), the rows used and their
    standard deviation (the stick-slip scatter that limits how small an error can be told)."""
    t, v = [], []
    for k, time in enumerate(series["time"]):
        if t0 - 1e-12 <= time <= t1 + 1e-12 and all(series[f"fit_points_{p}"][k] > 0 for p in probes):
            t.append(time)
            v.append(sum(series[f"theta_{p}"][k] for p in probes) / len(probes))
    if len(v) < 3:
        return math.nan, math.nan, len(v), math.nan
    mt, mv = sum(t) / len(t), sum(v) / len(v)
    sxx = sum((x - mt) ** 2 for x in t)
    slope = sum((x - mt) * (y - mv) for x, y in zip(t, v)) / sxx if sxx > 0 else 0.0
    std = math.sqrt(sum((y - mv) ** 2 for y in v) / (len(v) - 1))
    return mv, slope * (t1 - t0), len(v), std


def angle_status(theta, trend, tolerance):
    """ok, or why the angle is not a steady measurement."""
    if not math.isfinite(theta):
        return "not measured (fewer than 3 rows with an angle in the window)"
    return "ok" if abs(trend) < tolerance else "not steady"


def capsph_run(capsph, scene, run_dir, overrides, extra=()):
    os.makedirs(run_dir, exist_ok=True)
    argv = [capsph, "run", scene, "--out", run_dir, "--quiet", "--threads", "1", *extra]
    for o in overrides:
        argv += ["--set", o]
    return run_child(argv, run_dir + ".log")


def resolved_liquid_strength(record):
    """s_ll the program derived from `surface_tension` (resolved parameters of a run record)."""
    try:
        params = tomllib.loads(record["run"]["parameters"])
        return params["pair_force"]["strength"][0]["s"]
    except (KeyError, IndexError, tomllib.TOMLDecodeError):
        return math.nan


def warnings_note(*records):
    """The program's own warnings (e.g. compression above 10 %), shortened."""
    w = [x for r in records for x in r.get("summary", {}).get("warnings", [])]
    return f"; {len(w)} warning(s): {w[0][:120]}" if w else ""


def strength_note(record, s):
    got = resolved_liquid_strength(record)
    if math.isfinite(got) and not math.isclose(got, s.liquid_strength(), rel_tol=1e-9):
        return f"; s_ll {got:.6g} differs from the driver's {s.liquid_strength():.6g}: the liquid-solid ratio is off"
    return ""


ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def case_file(scene):
    """A case of the repository, parsed: the sweep follows its wall and its strengths."""
    with open(os.path.join(ROOT, scene), "rb") as f:
        return tomllib.load(f)


def run_model(run_dir):
    """The resolved parameters a `capsph run` recorded (run.toml), or ""."""
    return read_run_record(run_dir).get("run", {}).get("parameters", "")


def wetting_overrides(s, scene, solid):
    """A wetting problem's overrides for setting s: the common ones with the case's liquid-solid
    strength ratio kept, and the case's wall model scaled to the setting."""
    case = case_file(scene)
    strength = (solid, ts.liquid_solid_ratio(case, solid))
    return ts.common_overrides(s, materials=2, liquid_solid=strength) + ts.wall_overrides(s, case)


class OneRunProblem:
    """A problem measured from a single `capsph run` of its scene (the subclass gives
    overrides() and measure())."""

    def model(self, run_dir):
        return run_model(run_dir)

    def run(self, capsph, root, s, run_dir, smoke):
        child = capsph_run(capsph, os.path.join(root, self.scene), run_dir, self.overrides(s, smoke))
        row = {"status": status_of(child, "discretisation.precision"), "exit_code": child.exit_code,
               "cpu_s": child.cpu_seconds, "wall_s": child.wall_seconds}
        return self.measure(row, run_dir, s, smoke)


class LaplaceSigma:
    name, quantity, unit = "laplace_sigma", "sigma", "N/m"
    title = "Laplace drop: sigma"
    scene = "cases/laplace_drop.toml"
    base = ts.Setting("default", "", 2.5e-5)
    knob_values = None  # settings.KNOB_VALUES
    spacings = [3.75e-5, 2.5e-5, 1.875e-5, 1.25e-5]
    reference_value = ts.SIGMA
    reference_text = ("sigma = 0.073 N/m, the value every setting asks for (`surface_tension = 0.073`, "
                      "`calibration_ratio = 1.027`): the continuum sigma of the pair force times the "
                      "documented calibration ratio, a known answer independent of the numerics")
    # Radii fixed in metres (12, 18, 24 L0 at 25 um), so a finer L0 puts more particles in the
    # same drops and a coarser one brings the surface into the core (R/2 < range + support).
    radii = (3e-4, 4.5e-4, 6e-4)
    smoke_radii = (1e-4, 1.5e-4)
    smoke_overrides = ["time.relax_time=4e-5", "time.end=1e-4"]

    def overrides(self, s, smoke):
        return ts.common_overrides(s, materials=1) + (self.smoke_overrides if smoke else [])

    def model(self, run_dir):
        """The resolved parameters in the calibration file's inputs (before its radii)."""
        try:
            with open(os.path.join(run_dir, "sigma.toml"), "rb") as f:
                return tomllib.load(f)["calibration"]["inputs"].split("\nradii =")[0]
        except (OSError, KeyError, tomllib.TOMLDecodeError):
            return ""

    def run(self, capsph, root, s, run_dir, smoke):
        os.makedirs(run_dir, exist_ok=True)
        out = os.path.join(run_dir, "sigma.toml")
        if os.path.exists(out):
            os.remove(out)
        radii = self.smoke_radii if smoke else self.radii
        argv = [capsph, "calibrate", os.path.join(root, self.scene), "--radii",
                ",".join(ts.num(r) for r in radii), "--out", out, "--force", "--threads", "1"]
        for o in self.overrides(s, smoke):
            argv += ["--set", o]
        child = run_child(argv, run_dir + ".log")
        row = {"status": status_of(child, "discretisation.precision"), "exit_code": child.exit_code,
               "cpu_s": child.cpu_seconds, "wall_s": child.wall_seconds}
        return self.measure(row, run_dir, s, smoke)

    def measure(self, row, run_dir, s, smoke):
        out = os.path.join(run_dir, "sigma.toml")
        if row["exit_code"] not in (0, 1) or not os.path.exists(out):
            return row
        with open(out, "rb") as f:
            cal = tomllib.load(f)
        # Exit 1 with a written file: the jumps are not a line through the origin. The slope is
        # still a measured sigma, so it is kept, with the warning as its status.
        row["status"] = "ok" if row["exit_code"] == 0 else "fit warning"
        res = cal["result"]
        row.update(program_of(cal), measured=res["measured_sigma"], scatter=res["slope_error"],
                   note=f"intercept {res['intercept']:.3g} Pa, rms {res['rms_residual']:.3g} Pa",
                   steps=sum(d["steps"] for d in cal.get("drop", [])))
        return row


class SessileTheta(OneRunProblem):
    name, quantity, unit = "sessile_theta", "theta", "deg"
    title = "Sessile drop: static contact angle"
    scene = "cases/sessile_drop.toml"
    base = ts.Setting("default", "", 5e-5)
    knob_values = None
    spacings = [6.25e-5, 5e-5, 3.3333333333333335e-5, 2.5e-5]  # the 1 x 0.5 mm drop divides by each
    reference_value = None  # the finest L0 of the sweep
    reference_text = ("the angle at the finest L0 (25 um, 4x the particles per length), other knobs at "
                      "the default: the converged value. The calibration's 65-degree target is not used: "
                      "the advancing angle moves ~3 degrees per 0.016 of s_ls/s_ll (stick-slip, "
                      "docs/sessile.md), so it measures the calibration, not the numerics")
    solid = "solid"  # the substrate's material in the case
    end, window = 12e-3, 3e-3
    smoke_end, smoke_window = 4e-4, 2e-4

    def overrides(self, s, smoke):
        end = self.smoke_end if smoke else self.end
        series = 2e-5 if smoke else 1e-4
        t = s.wall_layers() * s.spacing  # substrate as thick as the pair-force range
        o = wetting_overrides(s, self.scene, self.solid)
        o += [f"block.substrate.min=[-2.4e-3, {ts.num(-t)}]",
              f"domain.min=[-2.5e-3, {ts.num(-(t + s.spacing))}]",
              # the probes' fit window [2h, 5h] of the calibration (8h reaches the other line)
              f"contact_angle.left.window=[{ts.num(2 * s.h)}, {ts.num(5 * s.h)}]",
              f"contact_angle.right.window=[{ts.num(2 * s.h)}, {ts.num(5 * s.h)}]",
              f"time.end={ts.num(end)}", "output.snapshot_interval=0",
              f"output.series_interval={ts.num(series)}"]
        return o

    def measure(self, row, run_dir, s, smoke):
        end, window = (self.smoke_end, self.smoke_window) if smoke else (self.end, self.window)
        record = read_run_record(run_dir)
        row.update(program_of(record), steps=record.get("summary", {}).get("steps"))
        if row["exit_code"] != 0:
            return row
        theta, trend, n, std = window_mean(read_series(run_dir), ("left", "right"), end - window, end)
        row.update(measured=theta, scatter=std,
                   note=f"trend {trend:+.2f} deg over the last {window * 1e3:g} ms ({n} rows)"
                        + warnings_note(record) + strength_note(record, s))
        row["status"] = angle_status(theta, trend, 0.5)
        return row


class TubeThetaD:
    name, quantity, unit = "tube_theta_d", "theta_d", "deg"
    title = "Capillary tube: dynamic angle, advancing at 20 mm/s"
    scene = "cases/tube_quick.toml"
    base = ts.Setting("default", "", 5e-5)
    knob_values = None
    spacings = [6e-5, 5e-5, 3.75e-5, 2.5e-5]  # the 1.2 x 1.8 mm column divides by each
    reference_value = None
    reference_text = ("theta_d at the finest L0 (25 um, the paper's resolution), other knobs at the "
                      "default, same protocol: the converged value (the tube has no known answer)")
    solid = "wall"  # the walls' and the substrate's material in the case
    speed, ramp = 0.02, 5e-4
    relax, move, window = 20e-3, 8e-3, 4e-3
    smoke_relax, smoke_move, smoke_window = 3e-4, 3e-4, 1.5e-4

    def overrides(self, s, smoke):
        """The relaxation run's; the moving run adds the motion and its end."""
        relax = self.smoke_relax if smoke else self.relax
        series = 2e-5 if smoke else 1e-4
        t = s.wall_layers() * s.spacing
        o = wetting_overrides(s, self.scene, self.solid)
        o += [f"wall.tube.layers={s.wall_layers()}",
              f"block.substrate.min=[0.0, {ts.num(-t)}]",
              f"domain.min=[{ts.num(-(t + s.spacing))}, -1.5e-3]",
              f"domain.max=[{ts.num(1.2e-3 + t + s.spacing)}, 3.2e-3]",
              # eta* per pair scales with L0 so the friction per unit wall length stays the same:
              # at fixed eta* halving L0 doubles the rate effect (docs/tube.md).
              f"interfacial_viscosity.eta={ts.num(0.002 * s.spacing / 5e-5)}",
              f"interfacial_viscosity.cutoff={ts.num(2 * s.spacing)}",
              "output.snapshot_interval=0", f"output.series_interval={ts.num(series)}",
              f"time.end={ts.num(relax)}"]
        return o

    def model(self, run_dir):
        return run_model(os.path.join(run_dir, "relax"))

    def run(self, capsph, root, s, run_dir, smoke):
        relax, move = (self.smoke_relax, self.smoke_move) if smoke else (self.relax, self.move)
        o = self.overrides(s, smoke)
        scene = os.path.join(root, self.scene)
        relax_dir, move_dir = os.path.join(run_dir, "relax"), os.path.join(run_dir, "move")
        # The study's protocol (docs/study.md): relax at rest, branch off its checkpoint, move.
        first = capsph_run(capsph, scene, relax_dir, o)
        row = {"status": status_of(first, "discretisation.precision"), "exit_code": first.exit_code,
               "cpu_s": first.cpu_seconds, "wall_s": first.wall_seconds}
        if first.exit_code != 0:
            row["note"] = "failed in the relaxation run"
            row.update(program_of(read_run_record(relax_dir)))
            return row
        stop, ramp = relax + move, min(self.ramp, move / 4)
        moving = [x for x in o if not x.startswith("time.end=")]  # it ends later
        second = capsph_run(capsph, scene, move_dir, moving + [
            f"motion[0].velocity=[0.0, {ts.num(self.speed)}]", f"motion[0].start={ts.num(relax)}",
            f"motion[0].ramp={ts.num(ramp)}", f"motion[0].stop={ts.num(stop)}",
            f"time.end={ts.num(stop)}"], extra=("--start-from", relax_dir))
        row.update(status=status_of(second), exit_code=second.exit_code,
                   cpu_s=first.cpu_seconds + second.cpu_seconds,
                   wall_s=first.wall_seconds + second.wall_seconds)
        if second.exit_code != 0:
            row["note"] = "failed in the moving run"
        return self.measure(row, run_dir, s, smoke)

    def measure(self, row, run_dir, s, smoke):
        relax, move, window = ((self.smoke_relax, self.smoke_move, self.smoke_window) if smoke
                               else (self.relax, self.move, self.window))
        relax_dir, move_dir = os.path.join(run_dir, "relax"), os.path.join(run_dir, "move")
        first, record = read_run_record(relax_dir), read_run_record(move_dir)
        steps = [r.get("summary", {}).get("steps") for r in (first, record)]
        row.update(steps=sum(x for x in steps if x), **program_of(record or first))
        if row["exit_code"] != 0:
            return row
        stop, probes = relax + move, ("left", "right")
        theta_s = window_mean(read_series(relax_dir), probes, relax - window / 2, relax)[0]
        theta_d, trend, n, std = window_mean(read_series(move_dir), probes, stop - window, stop)
        row.update(measured=theta_d, theta_static=theta_s, scatter=std,
                   note=f"theta_s {theta_s:.2f}, trend {trend:+.2f} deg over the last "
                        f"{window * 1e3:g} ms ({n} rows)" + warnings_note(first, record)
                        + strength_note(record, s))
        row["status"] = angle_status(theta_d, trend, 1.0)  # the study's quick-preset tolerance
        return row


class DamBreakFront(OneRunProblem):
    name, quantity, unit = "dam_break_front", "front", "m"
    title = "Dam break: front position at t = 0.2 s"
    scene = "cases/dam_break.toml"
    base = ts.Setting("default", "", 0.01, sound_speed=63.0)
    # No pair force and no wetting: range has no meaning; c around the case's 63 m/s (10x the
    # largest speed, sqrt(2 g H) = 6.3 m/s) rather than the capillary cases' 10 m/s.
    knob_values = {"kernel": ts.KNOB_VALUES["kernel"], "h_over_L0": ts.KNOB_VALUES["h_over_L0"],
                   "safety": ts.KNOB_VALUES["safety"], "sound_speed": [44.0, 88.0, 126.0],
                   "precision": ts.KNOB_VALUES["precision"]}
    spacings = [0.02, 0.01, 1 / 150, 0.005]  # the 1 x 2 m column and the 4 x 3 m tank divide by each
    reference_value = None
    reference_text = ("the front at the finest L0 (5 mm, 4x the particles per length), other knobs at "
                      "the default: the converged value. Front: the largest x of a fluid particle, "
                      "from the left wall (the column's initial width is 1 m), at t = 0.2 s, when it "
                      "has run about 0.43 m and before it reaches the far wall")
    end, smoke_end = 0.2, 0.002

    def overrides(self, s, smoke):
        margin = 3 * s.spacing  # the tank's three wall layers of L0
        o = [f"discretisation.spacing={ts.num(s.spacing)}", f"discretisation.kernel={s.kernel}",
             f"discretisation.h_over_spacing={ts.num(s.h_over_spacing)}",
             f"time.safety={ts.num(s.safety)}",
             f"domain.min=[{ts.num(-margin)}, {ts.num(-margin)}]",
             f"domain.max=[{ts.num(4.0 + margin)}, 5.0]",
             f"time.end={ts.num(self.smoke_end if smoke else self.end)}",
             "output.snapshot_interval=0"]
        o += [f"material[{m}].sound_speed={ts.num(s.sound_speed)}" for m in range(2)]
        if s.precision:
            o.append(f"discretisation.precision={s.precision}")
        return o

    def measure(self, row, run_dir, s, smoke):
        record = read_run_record(run_dir)
        row.update(program_of(record), steps=record.get("summary", {}).get("steps"))
        snaps = capsph_snapshot.snapshot_files(run_dir)
        if row["exit_code"] != 0 or not snaps:
            return row
        state = capsph_snapshot.read_state(snaps[-1])  # the end: snapshots land on it
        end = self.smoke_end if smoke else self.end
        front = state["x"][state["kind"] == 0].max()
        row.update(measured=float(front), scatter=None,
                   note=f"front at t = {state['time']:.6g} s" + warnings_note(record))
        row["status"] = "ok" if math.isclose(state["time"], end, rel_tol=1e-9) else \
            f"not measured (the last snapshot is at {state['time']:.6g} s, not {end:g} s)"
        return row


PROBLEMS = [LaplaceSigma(), SessileTheta(), TubeThetaD(), DamBreakFront()]
