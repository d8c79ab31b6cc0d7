"""Reads a capsph snapshot file (docs/output_format.md) back into the solver's particle fields.

The file is laid out for ParaView (positions as /coordinates (N, 3), velocity and acceleration
as (N, 3) vectors, density and pressure split into a fluid and a solid array with NaN for the
other kind). Analysis wants the solver's fields instead: read_state() returns x, y, vx, vy,
ax, ay, rho and p for every particle (the split arrays joined again, bit for bit), and every
other field as stored. Uses Debian's python3-h5py and numpy (/usr/bin/python3).

    import capsph_snapshot
    s = capsph_snapshot.read_state("RUN/snapshots/snap_000010.h5")
    fluid = s["kind"] == 0
    print(s["time"], s["x"][fluid].max(), s["legend"]["material"])
"""
import glob
import os

import h5py
import numpy as np

# (N, 3) datasets and the state fields their first two columns are.
VECTORS = {"coordinates": ("x", "y"), "velocity": ("vx", "vy"), "acceleration": ("ax", "ay"),
           "surface_normal": ("surface_nx", "surface_ny")}
SOLID_PREFIX = "solid_"  # solid_rho, solid_p: the solids' values of rho and p
FORMAT_VERSION = 2


def snapshot_files(run_dir):
    """The snapshots of a run directory, in the order they were written."""
    return sorted(glob.glob(os.path.join(run_dir, "snapshots", "snap_*.h5")))


def snapshot_path(path):
    """A snapshot file as given, or the last snapshot of a run directory."""
    if os.path.isdir(path):
        snaps = snapshot_files(path)
        if not snaps:
            raise SystemExit(f"{path}: no snapshots/snap_*.h5")
        return snaps[-1]
    return path


def read_state(path):
    """{field: array} of the solver's fields, plus "time", "step", "legend" ({index field:
    [names by value]}; empty for a checkpoint), "scene_name" and "parameters" (the resolved
    scene, TOML text). Reads a checkpoint.h5 too (its /fields are the state as it is)."""
    with h5py.File(path, "r") as f:
        out = {"time": float(f.attrs["time"]), "step": int(f.attrs["step"]),
               "scene_name": f["run/scene_name"][()].decode(),
               "parameters": f["run/parameters"][()].decode()}
        stored = {k: f["fields"][k][()] for k in f["fields"]}
        if f.attrs["format"] == b"capsph-checkpoint":
            return {**out, "legend": {}, **stored}
        version = int(f.attrs["format_version"])
        if version != FORMAT_VERSION:
            raise ValueError(f"{path}: snapshot format_version {version}, this reader knows "
                             f"{FORMAT_VERSION} (docs/output_format.md)")
        stored["coordinates"] = f["coordinates"][()]
        out["legend"] = {k: [n.decode() for n in f["legend"][k][()]] for k in f["legend"]}
    solid = stored["kind"] != 0
    for name, values in stored.items():
        if name in VECTORS:
            out[VECTORS[name][0]], out[VECTORS[name][1]] = values[:, 0], values[:, 1]
        elif name.startswith(SOLID_PREFIX) and name[len(SOLID_PREFIX):] in stored:
            continue
        elif SOLID_PREFIX + name in stored:
            out[name] = np.where(solid, stored[SOLID_PREFIX + name], values)
        else:
            out[name] = values
    return out
