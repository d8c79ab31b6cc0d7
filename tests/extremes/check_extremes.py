#!/usr/bin/python3
"""Checks of the extremes suite (tests/extremes/run_extremes.sh, docs/extremes.md).

Every subcommand reads a capsph output directory, asserts one property against a known answer
and prints one line `RESULT: <measured accuracy>` (the driver puts it in the table). A failed
assertion prints `FAIL: <what>` and exits 1. Tolerances are explained where they are set.

Several checks can run in one process, separated by '+': `finite DIR + layer DIR`.

  finite DIR                        no NaN/Inf in series.csv, any HDF5 dataset or attribute, run.toml
  single_fall DIR                   a lone particle in free fall: y = y0 - g t^2/2, vy = -g t
  single_exit DIR STDOUT            the same particle leaving the domain: exit-3 diagnosis
  layer DIR                         a one-particle row at the Monaghan-Kajtar equilibrium height
  layer_noclamp DIR                 the same row without the EOS clamp: contracts, stays finite
  column DIR C H [RC STDOUT strict|lax]
                                    dam break: max compression against (V_max/c)^2, or (exit 3)
                                    the particle that left through a wall
  sigma DIR C RADIUS RELAX          Laplace drop: core compression against the Tait/virial balance
  dt_probe DIR                      prints the adaptive dt of the first step (the stable limit)
  tank DIR DT_LIMIT MULTIPLE [REF]  hydrostatic tank at a fixed dt: warning and p = rho0 g (H - y)
  substrate CTL DIR V START RAMP [LINEAR_REF]
                                    tube with a moving substrate, against the v = 0 branch CTL
  refused STDERR DIR PHRASE...      a scene refused before the run: every PHRASE in the error,
                                    the file and key named, no output directory DIR

Over 400 lines: one subcommand per row of the extremes table, sharing the readers at the top.
"""
import math
import os
import re
import sys
import tomllib

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import capsph_snapshot  # noqa: E402

EPS = np.finfo(float).eps


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def check(condition, message):
    if not condition:
        fail(message)


def read_series(out):
    with open(os.path.join(out, "series.csv")) as f:
        lines = [l for l in f if not l.startswith("#")]
    names = lines[0].strip().split(",")
    rows = [[float(v) for v in l.strip().split(",")] for l in lines[1:] if l.strip()]
    data = np.array(rows, dtype=float).reshape(len(rows), len(names))
    return {n: data[:, k] for k, n in enumerate(names)}


def read_snapshots(out):
    """[(time, step, fields sorted by id)], in the order written."""
    snaps = []
    for path in capsph_snapshot.snapshot_files(out):
        s = capsph_snapshot.read_state(path)
        order = np.argsort(s["id"])
        fields = {k: v[order] for k, v in s.items() if isinstance(v, np.ndarray)}
        snaps.append((s["time"], s["step"], fields))
    check(snaps, f"{out}: no snapshot")
    return snaps


def read_record(out):
    with open(os.path.join(out, "run.toml"), "rb") as f:
        return tomllib.load(f)


def check_compression_warning(out, compression):
    """The solver warns once when the fluid compresses by more than 10 % (max rho/rho0 - 1 at any
    force evaluation, src/solver/simulation.cpp). `compression`: the largest seen in the output,
    which samples fewer steps, so it can only be lower: above 10 % the warning must be there;
    below 6 % (a margin for the unsampled steps) it must not."""
    w = [x for x in warnings_of(out) if "fluid compressed by" in x]
    if compression > 0.10:
        check(w, f"compression {compression * 100:.2f} % without the compression warning")
    if compression < 0.06:
        check(not w, f"compression {compression * 100:.2f} % but warned: {w}")
    if w:
        m = re.search(r"fluid compressed by ([0-9.eE+-]+) %", w[0])
        check(m is not None and float(m.group(1)) > 10, f"warning does not report > 10 %: {w[0]}")


def warnings_of(out):
    return read_record(out)["summary"].get("warnings", [])


def scene_parameters(out):
    """The resolved parameters the run recorded (run.toml [run] parameters, TOML text)."""
    return tomllib.loads(read_record(out)["run"]["parameters"])


# ---- finite -------------------------------------------------------------------------------

def split_nan_mask(f, item_name):
    """Where a snapshot's fluid-only (rho) or solid-only (solid_rho) array is NaN by design."""
    fmt = f.attrs.get("format")
    fmt = fmt.decode() if isinstance(fmt, bytes) else fmt
    if fmt != "capsph-snapshot" or not item_name.startswith("fields/"):
        return None
    name = item_name[len("fields/"):]
    prefix = capsph_snapshot.SOLID_PREFIX
    solid = f["fields/kind"][()] != 0
    if name.startswith(prefix) and "fields/" + name[len(prefix):] in f:
        return ~solid
    if "fields/" + prefix + name in f:
        return solid
    return None


def cmd_finite(out):
    files = 0
    values = 0
    for root, _, names in os.walk(out):
        for name in sorted(names):
            path = os.path.join(root, name)
            if name == "series.csv":
                with open(path) as f:
                    lines = [l for l in f if not l.startswith("#")]
                for n, line in enumerate(lines[1:], start=2):
                    for cell in line.strip().split(","):
                        v = float(cell)
                        check(math.isfinite(v), f"{path}: non-finite value '{cell}' in data line {n}")
                        values += 1
                files += 1
            elif name.endswith(".h5"):
                def visit(item_name, obj, path=path):
                    nonlocal values
                    for key, attr in obj.attrs.items():
                        a = np.asarray(attr)
                        if a.dtype.kind in "fc":
                            check(np.isfinite(a).all(), f"{path}: attribute {item_name}@{key} not finite")
                    if isinstance(obj, h5py.Dataset) and obj.dtype.kind in "fc":
                        data = obj[()]
                        # A snapshot's split arrays (rho / solid_rho, p / solid_p) are NaN on the
                        # other kind by design (docs/output_format.md): exactly there, and
                        # finite everywhere else.
                        nan_by_design = split_nan_mask(obj.file, item_name)
                        if nan_by_design is not None:
                            check(np.array_equal(np.isnan(data), nan_by_design),
                                  f"{path}: dataset {item_name} is NaN elsewhere than on the other kind")
                            data = data[~nan_by_design]
                        check(np.isfinite(data).all(),
                              f"{path}: dataset {item_name} has {np.size(data) - np.isfinite(data).sum()} "
                              "non-finite values")
                        values += np.size(data)
                with h5py.File(path, "r") as f:
                    visit("/", f)
                    f.visititems(visit)
                files += 1
            elif name == "run.toml":
                def walk(node, key=""):
                    nonlocal values
                    if isinstance(node, dict):
                        for k, v in node.items():
                            walk(v, key + "." + k)
                    elif isinstance(node, list):
                        for v in node:
                            walk(v, key)
                    elif isinstance(node, float):
                        check(math.isfinite(node), f"{path}: {key} = {node}")
                        values += 1
                walk(read_record(out))
                files += 1
    check(files >= 2, f"{out}: only {files} output files to check")
    print(f"RESULT: {files} files, {values} values, all finite")


# ---- a single particle ----------------------------------------------------------------------

def cmd_single_fall(out):
    snaps = read_snapshots(out)
    g = 9.81
    _, _, f0 = snaps[0]
    check(len(f0["x"]) == 1, f"{len(f0['x'])} particles, expected 1")
    x0, y0 = f0["x"][0], f0["y"][0]
    worst_y = worst_v = 0.0
    for t, step, f in snaps:
        # Leapfrog is exact for a constant acceleration; what remains is rounding: each of the
        # `step` steps rounds y and vy once (a few eps of the largest magnitude involved).
        scale_y = abs(y0) + 0.5 * g * t * t
        tol_y = 8 * (step + 1) * EPS * max(scale_y, 1e-300)
        tol_v = 8 * (step + 1) * EPS * max(g * t, 1e-300)
        ey = abs(f["y"][0] - (y0 - 0.5 * g * t * t))
        ev = abs(f["vy"][0] + g * t)
        check(ey <= tol_y, f"t = {t}: y = {f['y'][0]!r}, expected {y0 - 0.5 * g * t * t!r} (error {ey:.3e} > {tol_y:.3e})")
        check(ev <= tol_v, f"t = {t}: vy = {f['vy'][0]!r}, expected {-g * t!r} (error {ev:.3e} > {tol_v:.3e})")
        check(f["x"][0] == x0 and f["vx"][0] == 0, f"t = {t}: the particle moved sideways")
        check(f["ay"][0] == -g and f["ax"][0] == 0, f"t = {t}: acceleration ({f['ax'][0]}, {f['ay'][0]}), expected (0, -g)")
        worst_y, worst_v = max(worst_y, ey), max(worst_v, ev)
    t_end = snaps[-1][0]
    check(abs(t_end - 0.4) < 1e-12, f"last snapshot at t = {t_end}, expected the end time 0.4 s")
    check(snaps[-1][2]["y"][0] < y0 - 0.7, "the particle did not fall")
    s = read_series(out)
    m = f0["mass"][0]
    check(np.allclose(s["momentum_y"], -m * g * s["time"], rtol=1e-12, atol=1e-15),
          "series momentum_y differs from -m g t")
    print(f"RESULT: {len(snaps)} snapshots to t = {t_end:g} s (fell {y0 - snaps[-1][2]['y'][0]:.4f} m): "
          f"max error of y against y0 - g t^2/2: {worst_y:.1e} m, of vy against -g t: {worst_v:.1e} m/s")


def cmd_refused(stderr_path, out, *phrases):
    with open(stderr_path) as f:
        text = f.read()
    check(re.search(r"capsph: error: \S+\.toml:\d+: key '[^']+'", text) is not None,
          "the error does not name the scene file, its line and the key")
    for phrase in phrases:
        check(phrase in text, f"the error does not say '{phrase}'")
    check(not os.path.exists(out), f"output directory {out} was created")
    print(f"RESULT: refused before the run, no output; '{text.strip().splitlines()[0][:150]}...'")


def cmd_single_exit(out, stdout_path):
    with open(stdout_path) as f:
        text = f.read()
    number = r"([-+0-9.eE]+)"
    m = re.search(r"failed: step (\d+), t = " + number + r" s: 1 particle\(s\) left the domain \[" +
                  number + ", " + number + r"\] x \[" + number + ", " + number +
                  r"\] m; first: id (\d+) at \(" + number + ", " + number +
                  r"\) with velocity \(" + number + ", " + number + r"\) m/s", text)
    check(m is not None, "no 'left the domain' diagnosis for exactly one particle in stdout")
    step, t = int(m.group(1)), float(m.group(2))
    ymin = float(m.group(5))
    pid, x, y, vx, vy = int(m.group(7)), *map(float, m.group(8, 9, 10, 11))
    check("check walls, the time step" in text, "the diagnosis does not name walls and the time step")
    g, y0 = 9.81, 0.005
    dt = 0.25 * 1.3 * 0.01 / 10.0  # the acoustic limit 0.25 h/c, the step of this scene
    t_exit = math.sqrt(2 * (y0 - ymin) / g)
    check(pid == 0, f"id {pid}, expected 0")
    # It must stop at the first step that ends below the domain: t_exit <= t < t_exit + dt.
    check(t_exit <= t * (1 + 1e-5) and t - dt < t_exit,
          f"stopped at t = {t} s, but the particle crosses y = {ymin} at {t_exit:.6f} s (dt {dt})")
    # The message prints 6 significant digits. The position is the drifted one at t; the velocity
    # is the half-step velocity v(t - dt/2) of the kick-drift-kick step that was interrupted.
    check(abs(y - (y0 - 0.5 * g * t * t)) <= 1e-5 * abs(y), f"reported y = {y}, expected {y0 - 0.5 * g * t * t:.6g}")
    check(abs(vy + g * (t - dt / 2)) <= 1e-5 * abs(vy), f"reported vy = {vy}, expected {-g * (t - dt / 2):.6g}")
    check(x == 0.005 and vx == 0, f"reported x = {x}, vx = {vx}")
    kept = re.search(r"The last good snapshot is kept: (\S+) \(step (\d+), t = " + number + r" s\)", text)
    check(kept is not None, "the last good snapshot is not named")
    check(os.path.isfile(kept.group(1)), f"named snapshot {kept.group(1)} does not exist")
    check(float(kept.group(3)) <= t, "the kept snapshot is later than the failure")
    check(not os.path.exists(os.path.join(out, "checkpoint.h5")), "a checkpoint of the diverged state was written")
    status = read_record(out)["summary"]["status"]
    check(status.startswith("failed: step") and "left the domain" in status, f"run.toml status: {status}")
    print(f"RESULT: stopped at step {step}, t = {t:g} s (crossing at {t_exit:.6f} s): "
          f"'1 particle(s) left the domain', id 0 at y = {y:g} m (analytic {y0 - 0.5 * g * t * t:.6g}), "
          f"vy = {vy:g} m/s = -g (t - dt/2); kept {os.path.basename(kept.group(1))}")


# ---- a layer one particle thick ---------------------------------------------------------------

def mk_force_y(y, x, solid_x, solid_y, k_over_beta, h, m_a, m_k):
    """Vertical Monaghan-Kajtar acceleration on a fluid particle at (x, y) (docs/method.md §4)."""
    rx, ry = x - solid_x, y - solid_y
    r = np.hypot(rx, ry)
    q = r / h
    near = q < 2
    phi = 1.77 / 32 * (1 + 2.5 * q + 2 * q * q) * (2 - q) ** 5
    f = k_over_beta * phi * 2 * m_k / ((m_a + m_k) * r * r) * ry
    return f[near].sum()


def mk_equilibrium(x, solid_x, solid_y, k_over_beta, h, m_a, m_k, g, lo, hi):
    """Height where the wall force equals g, by bisection (the force falls with height)."""
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if mk_force_y(mid, x, solid_x, solid_y, k_over_beta, h, m_a, m_k) > g:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def cmd_layer(out):
    p = scene_parameters(out)
    L0 = p["discretisation"]["spacing"]
    h = p["discretisation"]["h_over_spacing"] * L0
    wall = p["repulsive_wall"]
    h_w = wall["range"] if wall["range"] > 0 else h
    kb = wall["strength"] / wall["spacing_ratio"]
    g = -p["physics"]["gravity"][1]
    snaps = read_snapshots(out)
    _, _, first = snaps[0]
    t, _, last = snaps[-1]
    fluid, solid = last["kind"] == 0, last["kind"] == 1
    check(fluid.sum() == 40, f"{fluid.sum()} fluid particles, expected one row of 40")
    check(len(set(first["y"][first["kind"] == 0])) == 1, "the block is not one particle thick")
    sx, sy = last["x"][solid], last["y"][solid]
    top = sy.max()
    m_a, m_k = last["mass"][fluid][0], last["mass"][solid][0]
    worst = 0.0
    y_eq_all = []
    for x, y in zip(last["x"][fluid], last["y"][fluid]):
        y_eq = mk_equilibrium(x, sx, sy, kb, h_w, m_a, m_k, g, top + 1e-3 * L0, top + 2 * h_w)
        y_eq_all.append(y_eq)
        worst = max(worst, abs(y - y_eq))
    y_eq = np.mean(y_eq_all)
    # Sensitivity: the height at which a wall force 1 % too strong would balance gravity.
    y_1pc = mk_equilibrium(0.0, sx, sy, kb * 1.01, h_w, m_a, m_k, g, top + 1e-3 * L0, top + 2 * h_w)
    shift_1pc = abs(y_1pc - mk_equilibrium(0.0, sx, sy, kb, h_w, m_a, m_k, g, top + 1e-3 * L0, top + 2 * h_w))
    # Tolerance 1e-4 L0: the relaxation damps the start (the row begins 0.05 L0 too high) by
    # e^-18; what is left is a free oscillation of < 1e-5 L0. 1e-4 L0 is 10x that and well below
    # the shift a 1 % error in the wall force would cause (4e-3 L0, printed), so the force law
    # itself is checked.
    tol = 1e-4 * L0
    check(worst <= tol, f"max |y - y_eq| = {worst:.3e} m > {tol:.1e} m (y_eq = {y_eq:.9f} m above solid top {top})")
    check(tol < shift_1pc, f"tolerance {tol:.1e} m is not below the 1 % force shift {shift_1pc:.1e} m")
    dx = np.abs(last["x"][fluid] - first["x"][fluid]).max()
    check(dx <= 1e-9 * L0, f"the row moved sideways by {dx:.2e} m (nothing acts along it)")
    vmax = np.hypot(last["vx"][fluid], last["vy"][fluid]).max()
    print(f"RESULT: row at {last['y'][fluid].mean() - top:.7e} m above the top solid row, analytic "
          f"Monaghan-Kajtar balance {y_eq - top:.7e} m: max error {worst:.1e} m = {worst / L0:.1e} L0 "
          f"(1 % force error would shift it {shift_1pc / L0:.1e} L0); sideways drift {dx:.0e} m, "
          f"speed <= {vmax:.1e} m/s at t = {t:g} s")


def cmd_layer_noclamp(out):
    snaps = read_snapshots(out)
    _, _, first = snaps[0]
    t, _, last = snaps[-1]
    fluid = last["kind"] == 0
    w0 = np.ptp(first["x"][first["kind"] == 0])
    w1 = np.ptp(last["x"][fluid])
    rho0 = 1000.0
    comp = last["rho"][fluid].max() / rho0 - 1
    p0 = first["p"][first["kind"] == 0].min()
    # The spurious tension of the deficient row, (c^2 rho0/7)((rho/rho0)^7 - 1) < 0, pulls the
    # row together: it must contract (here to about half its width), and stay finite and bounded.
    check(p0 < -0.5 * 10.0 ** 2 * rho0 / 7, f"initial EOS pressure {p0:.0f} Pa: the row is not under tension")
    check(w1 < 0.9 * w0, f"width {w0:.3f} -> {w1:.3f} m: the unclamped row did not contract")
    check(comp < 0.05, f"compression {comp:.3f} after the contraction")
    print(f"RESULT: initial EOS pressure {p0:.0f} Pa (tension); the row contracts from {w0:.3f} m to "
          f"{w1:.3f} m wide ({w1 / w0:.2f}) into a clump of max density {comp * 100:+.1f} %; finite")


# ---- sound speed: the dam break -----------------------------------------------------------------

def cmd_column(out, c, height, rc="0", stdout_path=None, strict="strict"):
    """rc 0: the run completed, check its compression against (V_max/c)^2; rc 3: it stopped, the
    diagnosis must be a particle leaving the domain through a wall, with the sound speed named.
    `strict`: also require that no fluid particle got into a wall (more than L0/4 past its face)."""
    c, height, rc = float(c), float(height), int(rc)
    g = 9.81
    p = scene_parameters(out)
    L0 = p["discretisation"]["spacing"]
    width = p["wall"][0]["max"][0]  # the tank's inner faces are x = 0, x = width and y = 0
    rho0 = p["material"][0]["density"]
    snaps = read_snapshots(out)
    vmax = comp = depth = 0.0
    inside = 0
    front0 = front1 = None
    for t, _, f in snaps:
        fl = f["kind"] == 0
        x, y = f["x"][fl], f["y"][fl]
        vmax = max(vmax, np.hypot(f["vx"][fl], f["vy"][fl]).max())
        comp = max(comp, f["rho"][fl].max() / rho0 - 1)
        past = np.maximum.reduce([-x, x - width, -y])  # distance past the nearest wall face
        depth = max(depth, past.max())
        inside = max(inside, int((past > 0.25 * L0).sum()))
        front1 = x.max()
        front0 = front1 if front0 is None else front0
    v_nominal = math.sqrt(2 * g * height)
    mach2 = (vmax / c) ** 2
    ratio = comp / mach2
    walls = (f"deepest fluid particle {depth / L0:.2f} L0 into a wall, {inside} particle(s) more than "
             "L0/4 inside at once")
    w = warnings_of(out)
    note = "no warning" if not w else "warning: " + "; ".join(w)
    if rc == 0:
        check_compression_warning(out, comp)
    if rc == 3:
        with open(stdout_path) as f:
            text = f.read()
        m = re.search(r"failed: step (\d+), t = ([0-9.eE+-]+) s: (\d+) particle\(s\) left the domain .*?"
                      r"first: id (\d+) at \(([0-9.eE+-]+), ([0-9.eE+-]+)\)", text)
        check(m is not None, "exit 3 without a 'left the domain' diagnosis")
        check("check walls" in text and "the sound speed" in text,
              "the diagnosis names neither the walls nor the sound speed")
        x, y = float(m.group(5)), float(m.group(6))
        wall_depth = p["wall"][0]["layers"] * L0
        check(x < -wall_depth or x > width + wall_depth or y < -wall_depth,
              f"particle left at ({x}, {y}), not through a wall")
        check(not os.path.exists(os.path.join(out, "checkpoint.h5")), "a checkpoint of the diverged state was written")
        print(f"RESULT: c = {c / v_nominal:.1f} sqrt(2gH): stopped at step {m.group(1)}, t = {m.group(2)} s: "
              f"{m.group(3)} particle(s) left the domain, id {m.group(4)} at ({x:g}, {y:g}) m, through the "
              f"{p['wall'][0]['layers']}-layer wall ('check walls ... and the sound speed'); up to the last "
              f"good snapshot: V_max {vmax:.2f} m/s, max compression {comp * 100:.2f} % = {ratio:.2f} x (V/c)^2, {walls}")
        return
    check(front1 - front0 > 0.25, f"the front moved only {front1 - front0:.3f} m: no collapse")
    # Weak compressibility: |drho/rho| ~ M^2 = (V/c)^2 (Monaghan 1994; docs/method.md section 1), an
    # order-of-magnitude law: the measured maximum compression must lie within a factor 2 of it.
    check(0.5 <= ratio <= 2.0, f"max compression {comp:.4f} is {ratio:.2f} x (V_max/c)^2 = {mach2:.4f}")
    # The dynamic-boundary wall holds the fluid out when c is large enough: no fluid particle
    # more than L0/4 past a wall face (the first wall row is L0/2 behind it).
    if strict == "strict":
        check(inside == 0, walls)
    print(f"RESULT: c = {c / v_nominal:.1f} sqrt(2gH); measured V_max {vmax:.2f} m/s (c/V = {c / vmax:.2f}); "
          f"max compression {comp * 100:.2f} % = {ratio:.2f} x (V/c)^2 = {mach2 * 100:.2f} %; {walls}; front "
          f"{front0:.2f} -> {front1:.2f} m; {note}")


# ---- surface tension x 10: the Laplace drop -------------------------------------------------------

def spline_psi(q):
    return np.where(q < 0.5, 1 - 6 * q * q + 6 * q ** 3, np.where(q < 1, 2 * (1 - q) ** 3, 0.0))


def spline_integral(power, pf):
    """int_0^range r^power F(r)/s dr for the scene's spline (docs/method.md section 3)."""
    hp = pf["range"]
    sp = pf["spline"]
    r = (np.arange(200000) + 0.5) * hp / 200000
    f = sp["repulsion"] * spline_psi(r / (sp["ratio"] * hp)) - sp["attraction"] * spline_psi(r / hp)
    return (r ** power * f).sum() * hp / 200000


def cmd_sigma(out, c, radius, relax):
    c, radius, relax = float(c), float(radius), float(relax)
    p = scene_parameters(out)
    L0 = p["discretisation"]["spacing"]
    h = p["discretisation"]["h_over_spacing"] * L0
    mat = p["material"][0]
    rho0, gamma = mat["density"], mat["eos_exponent"]
    check(mat["sound_speed"] == c, f"scene sound speed {mat['sound_speed']} != {c}")
    pf = p["pair_force"]
    s = max(abs(e["s"]) for e in pf["strength"])
    n = 1 / L0 ** 2
    sigma = abs(n * n / 3 * s * spline_integral(3, pf))           # continuum estimate (N/m)
    p_vir = abs(math.pi * n * n / 2 * s * spline_integral(2, pf))  # cohesive virial (Pa)
    # The time step the code must pick: the smallest of the acoustic and capillary limits
    # (docs/method.md section 1; no viscous limit binds: 0.125 h^2/nu = 1.3e-5 s).
    acoustic = 0.25 * h / c
    capillary = 0.25 * math.sqrt(rho0 * h ** 3 / (2 * math.pi * sigma))
    expected_dt, binding = min((acoustic, "acoustic"), (capillary, "capillary"))
    series = read_series(out)
    dt0 = series["dt"][0]
    # The code integrates the same continuum sigma by a 2000-point midpoint rule: 1e-6 relative.
    check(abs(dt0 / expected_dt - 1) < 1e-6,
          f"first dt {dt0!r}, expected the {binding} limit {expected_dt!r} (acoustic {acoustic:.4g}, capillary {capillary:.4g})")
    # Core compression: mean rho/rho0 - 1 inside R/2, averaged over the snapshots after the damped
    # relaxation. Known answer: the core's EOS pressure balances the cohesive virial, which grows
    # as the number density squared, plus the Laplace pressure sigma/R (sigma x 1.027, the
    # calibrated ratio of this spline, docs/capillary.md):
    #   (c^2 rho0/gamma)(x^gamma - 1) = |P_vir| x^2 + 1.027 sigma / R_area,   x = rho_core/rho0.
    cores = []
    for t, _, f in read_snapshots(out):
        if t < relax - 1e-12:
            continue
        r = np.hypot(f["x"] - f["x"].mean(), f["y"] - f["y"].mean())
        cores.append(f["rho"][r < radius / 2].mean() / rho0)
    check(cores, "no snapshot after the relaxation")
    measured = float(np.mean(cores)) - 1
    count = len(read_snapshots(out)[0][2]["x"])
    lo, hi = 1.0, 2.0
    for _ in range(200):
        x = 0.5 * (lo + hi)
        r_area = math.sqrt(count * L0 * L0 / (math.pi * x))
        if c * c * rho0 / gamma * (x ** gamma - 1) < p_vir * x * x + 1.027 * sigma / r_area:
            lo = x
        else:
            hi = x
    predicted = 0.5 * (lo + hi) - 1
    # 10 %: the continuum virial assumes pair correlation 1 (a lattice's virial is within 1.4 % of
    # it, docs/capillary.md) and the core still rings by +-2 % of its compression after the relaxation.
    check(abs(measured / predicted - 1) <= 0.10,
          f"core compression {measured:.4f}, Tait/virial balance predicts {predicted:.4f}")
    check_compression_warning(out, max(f["rho"].max() / rho0 - 1 for _, _, f in read_snapshots(out)))
    w = warnings_of(out)
    note = "no warning" if not w else "warning: " + "; ".join(w)
    print(f"RESULT: dt {dt0:.4g} s = {binding} limit (acoustic {acoustic:.3g}, capillary {capillary:.3g}); "
          f"sigma {sigma:.3f} N/m (continuum), core compression {measured * 100:.2f} % "
          f"(Tait/virial balance {predicted * 100:.2f} %); {note}")


# ---- fixed time step: the hydrostatic tank -------------------------------------------------------

def cmd_dt_probe(out):
    series = read_series(out)
    print(repr(float(series["dt"][0])))


def hydrostatic_fit(out, since):
    """Least-squares p = rho0 g_fit (H - y) over the bulk (2h above the bottom, 3h below the top),
    averaged over the snapshots from `since` on: (g_fit / g, H)."""
    p = scene_parameters(out)
    h = p["discretisation"]["h_over_spacing"] * p["discretisation"]["spacing"]
    rho0 = p["material"][0]["density"]
    g = -p["physics"]["gravity"][1]
    slopes, heights = [], []
    for t, _, f in read_snapshots(out):
        if t < since - 1e-12:
            continue
        fl = f["kind"] == 0
        y, pr = f["y"][fl], f["p"][fl]
        bulk = (y > 2 * h) & (y < y.max() - 3 * h)
        a = np.vstack([np.ones(bulk.sum()), y[bulk]]).T
        (c0, c1), *_ = np.linalg.lstsq(a, pr[bulk], rcond=None)
        slopes.append(-c1 / (rho0 * g))
        heights.append(c0 / -c1)
    check(slopes, "no snapshot after the relaxation")
    return float(np.mean(slopes)), float(np.mean(heights))


def cmd_tank(out, dt_limit, multiple, ref=None):
    dt_limit, multiple = float(dt_limit), float(multiple)
    p = scene_parameters(out)
    L0 = p["discretisation"]["spacing"]
    h = p["discretisation"]["h_over_spacing"] * L0
    c = p["material"][0]["sound_speed"]
    fill = p["block"][0]["max"][1]  # the column's fill height (m)
    check(abs(dt_limit / (0.25 * h / c) - 1) < 1e-12, f"reported limit {dt_limit} != 0.25 h/c = {0.25 * h / c}")
    dt = p["time"]["dt"]
    check(dt == float(repr(multiple * dt_limit)), f"time.dt = {dt}, expected {multiple} x {dt_limit}")
    series = read_series(out)
    check(np.all(series["dt"][1:-1] == dt), "the fixed dt was not used for every step")
    w = warnings_of(out)
    if multiple <= 1:
        check(not w, f"a fixed dt at the limit raised warnings: {w}")
        note = "no warning"
    else:
        check(len(w) == 1, f"expected one fixed-dt warning, got {w}")
        m = re.match(r"fixed dt = ([0-9.eE+-]+) s exceeds the acoustic \(0\.25 h/c\) limit ([0-9.eE+-]+) s", w[0])
        check(m is not None, f"warning does not name the acoustic limit: {w[0]}")
        check(abs(float(m.group(1)) / dt - 1) < 1e-5 and abs(float(m.group(2)) / dt_limit - 1) < 1e-5,
              f"warning values {m.group(1)}, {m.group(2)} != dt {dt}, limit {dt_limit}")
        note = "warning: " + w[0]
    relax = p["time"]["relax_time"]
    slope, height = hydrostatic_fit(out, relax)
    # Known answer p = rho0 g (H - y). Tolerance 5 % on the slope and one spacing on H: the
    # resolution error of this tank 0.1 s after a damped start (bands within 1-2 %, dynamic
    # boundary walls, deficient free surface; README: 0.7 % at t = 1 s).
    check(abs(slope - 1) <= 0.05, f"dp/dy = {slope:.4f} rho0 g")
    check(abs(height - fill) <= L0, f"fitted H = {height:.4f} m, fill height {fill} m")
    extra = ""
    if ref:
        ref_slope, ref_height = hydrostatic_fit(ref, relax)
        extra = f"; against the 1x run: slope {slope - ref_slope:+.1e}, H {height - ref_height:+.1e} m"
    print(f"RESULT: dt = {multiple:g} x {dt_limit:.4g} s, {len(series['dt'])} rows; dp/dy = {slope:.4f} rho0 g, "
          f"H = {height:.4f} m (fill {fill}){extra}; {note}")


# ---- the tube with a moving substrate --------------------------------------------------------------

def profile_integral(t, start, ramp):
    """Integral of the motion's profile (kernels/motion/prescribed_motion.hpp), seconds."""
    if t <= start:
        return 0.0
    if ramp > 0 and t < start + ramp:
        return (t - start) ** 2 / (2 * ramp)
    return 0.5 * ramp + (t - start - ramp)


def meniscus_area(theta_deg, a):
    """Area between a circular meniscus of contact angle theta in a slot of half-width a and the
    chord through its contact points (negative when it bulges, theta > 90)."""
    alpha = math.pi / 2 - math.radians(theta_deg)
    if abs(alpha) < 1e-6:
        return a * a * 2 * alpha / 3
    return a * a / math.sin(alpha) ** 2 * (alpha - math.sin(alpha) * math.cos(alpha))


def substrate_response(ctl, out, v, start, ramp):
    """Per snapshot: (t, substrate displacement D_s, centroid displacement D_l and contact-line
    displacement D_line relative to the v = 0 branch, predicted D_line); and the run's checks."""
    snaps, control = read_snapshots(out), read_snapshots(ctl)
    check(len(snaps) == len(control), "the branch and the control have different snapshots")
    s, sc = read_series(out), read_series(ctl)
    _, _, f0 = snaps[0]
    _, _, c0 = control[0]
    t0 = snaps[0][0]
    liquid = f0["kind"] == 0
    moving = (f0["kind"] == 1) & (f0["group"] == 0)
    fixed = (f0["kind"] == 1) & (f0["group"] < 0)
    check(moving.sum() > 0 and liquid.sum() > 0, "no substrate or no liquid")
    half_width = 0.6e-3
    rows = []
    worst_sub = 0.0
    for (t, step, f), (tc, _, g) in zip(snaps, control):
        check(t == tc, f"snapshot times differ: {t} / {tc}")
        d_s = v * (profile_integral(t, start, ramp) - profile_integral(t0, start, ramp))
        dy = f["y"][moving] - f0["y"][moving]
        # Rounding: the solids move by the exact integral of the profile each step; the sum of
        # `step` rounded positions can be off by a few ulp of |y| per step.
        tol = 4 * (step - snaps[0][1] + 1) * EPS * (np.abs(f["y"][moving]).max() + abs(d_s))
        err = np.abs(dy - d_s).max()
        check(err <= tol, f"t = {t}: substrate displacement off by {err:.3e} m (tolerance {tol:.1e})")
        check(np.all(f["x"][moving] == f0["x"][moving]), "the substrate moved sideways")
        check(np.all(f["y"][fixed] == f0["y"][fixed]) and np.all(f["x"][fixed] == f0["x"][fixed]),
              "a tube wall particle moved")
        phi = 0.0 if t < start else (t - start) / ramp if t < start + ramp else 1.0
        check(np.allclose(f["vy"][moving], v * phi, rtol=1e-9, atol=0),
              f"t = {t}: substrate velocity {f['vy'][moving][0]} != {v * phi} (the profile)")
        worst_sub = max(worst_sub, err)
        d_l = (f["y"][liquid].mean() - f0["y"][liquid].mean()) - (g["y"][liquid].mean() - c0["y"][liquid].mean())
        i = int(np.argmin(np.abs(s["time"] - t)))
        check(abs(s["time"][i] - t) < 1e-12 and sc["time"][i] == s["time"][i], f"no series row at t = {t}")
        for probe in ("left", "right"):
            check(s["fit_points_" + probe][i] > 0 and sc["fit_points_" + probe][i] > 0,
                  f"t = {t}: the {probe} probe found no interface")
        line = lambda ser, k: 0.5 * (ser["contact_y_left"][k] + ser["contact_y_right"][k])
        theta = lambda ser, k: 0.5 * (ser["theta_left"][k] + ser["theta_right"][k])
        i0 = int(np.argmin(np.abs(s["time"] - t0)))
        d_line = (line(s, i) - line(s, i0)) - (line(sc, i) - line(sc, i0))
        # A column of fixed area under a circular meniscus: the line sits S(theta)/(2a) above the
        # mean level, so a change of angle moves it against the column.
        pred = d_l + (meniscus_area(theta(s, i), half_width) - meniscus_area(theta(sc, i), half_width)) / (2 * half_width)
        rows.append((t, d_s, d_l, d_line, pred, theta(s, i), theta(sc, i)))
    return rows, worst_sub


def cmd_substrate(ctl, out, v, start, ramp, linear_ref=None):
    v, start, ramp = float(v), float(start), float(ramp)
    check(not warnings_of(out), f"warnings: {warnings_of(out)}")
    rows, worst_sub = substrate_response(ctl, out, v, start, ramp)
    t, d_s, d_l, d_line, pred, theta, theta_c = rows[-1]
    check(d_s > 0, "the substrate did not move")
    ratio = d_l / d_s
    # The liquid follows the substrate: its centroid moves with it, up to the ringing the start
    # excites in the column (its lowest vertical mode, period ~1.3 ms, amplitude ~v/omega: up to
    # 0.11 of the travel 1 ms after the ramp at every speed, measured). 25 % allowed.
    check(abs(ratio - 1) <= 0.25, f"centroid moved {ratio:.3f} x the substrate")
    # The contact line follows the centroid less the meniscus change the measured angle implies
    # (a circular meniscus of the probes' mean angle; Bond number 0.05). Checked from 0.5 ms after
    # the ramp, when the interface no longer accelerates (during the ramp the line lags this
    # quasi-static model by up to 0.3 of the travel so far): within 4 % of the travel at every
    # speed, measured; 10 % allowed.
    window = [r for r in rows if r[0] >= start + ramp + 5e-4 - 1e-12]
    check(len(window) >= 3, "fewer than 3 snapshots in the contact-line window")
    line_err = max(abs(r[3] - r[4]) / r[1] for r in window)
    check(line_err <= 0.10, f"contact line departs from centroid + meniscus by {line_err:.3f} of the travel")
    extra = ""
    if linear_ref:
        # Linear response: a speed 1e5 times smaller must give the same normalised response as
        # 20 mm/s (the motion is not lost to rounding). The 200 mm/s run departs from the 20 mm/s
        # one by up to 0.08 (non-linear); 0.05 allowed here, measured 0.01 (centroid) and 0.034
        # (line). LINEAR_REF = DIR:V[:TOL] may allow more: in mixed precision the float pair sums
        # add ~1e-7 of the accelerations (|a| ~ 100 m/s^2 in the meniscus) as noise, which over
        # 1 ms moves the liquid by ~1e-11 m, 0.06 of the 1.8e-10 m travel at 0.0002 mm/s.
        ref_v = float(linear_ref.split(":")[1])
        tol = float(linear_ref.split(":")[2]) if linear_ref.count(":") >= 2 else 0.05
        ref_rows, _ = substrate_response(ctl, linear_ref.split(":")[0], ref_v, start, ramp)
        dev = max(abs(a[2] / a[1] - b[2] / b[1]) for a, b in zip(rows, ref_rows) if a[1] > 0)
        dev_line = max(abs(a[3] / a[1] - b[3] / b[1]) for a, b in zip(rows, ref_rows)
                       if a[0] >= start + ramp + 5e-4 - 1e-12)
        check(dev <= tol, f"centroid response differs from the {ref_v} m/s run's by {dev:.3f} (normalised)")
        check(dev_line <= tol, f"line response differs from the {ref_v} m/s run's by {dev_line:.3f} (normalised)")
        extra = f"; normalised response = the {ref_v * 1e3:g} mm/s run's within {dev:.3f} (centroid), {dev_line:.3f} (line)"
    print(f"RESULT: after {t - start:.2e} s the substrate moved {d_s:.4e} m (error {worst_sub:.0e} m); "
          f"centroid {ratio:.3f} x, contact line {d_line / d_s:.3f} x (meniscus model {pred / d_s:.3f}, "
          f"max departure {line_err:.3f}); angle {theta:.2f} vs {theta_c:.2f} deg at rest{extra}")


def main():
    if len(sys.argv) < 3:
        print(__doc__)
        sys.exit(2)
    commands = {
        "finite": cmd_finite, "single_fall": cmd_single_fall, "single_exit": cmd_single_exit,
        "layer": cmd_layer, "layer_noclamp": cmd_layer_noclamp, "column": cmd_column,
        "sigma": cmd_sigma, "dt_probe": cmd_dt_probe, "tank": cmd_tank, "substrate": cmd_substrate,
        "refused": cmd_refused,
    }
    # Several checks in one process (saves an interpreter and h5py start per check):
    #   check_extremes.py finite DIR + layer DIR
    args, status = sys.argv[1:], 0
    while args:
        cut = args.index("+") if "+" in args else len(args)
        command, rest = args[:cut], args[cut + 1:]
        try:
            commands[command[0]](*command[1:])
        except SystemExit as e:
            status = status or (e.code if isinstance(e.code, int) else 1)
        except Exception as e:  # a broken output file is a failure of the case, not of the script
            print(f"FAIL: {command[0]}: {type(e).__name__}: {e}")
            status = 1
        args = rest
    sys.exit(status)


if __name__ == "__main__":
    main()
