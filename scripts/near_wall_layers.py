#!/usr/bin/python3
"""The structure of the fluid next to straight walls in one snapshot (docs/walls.md).

    /usr/bin/python3 scripts/near_wall_layers.py RUN_DIR_OR_SNAPSHOT WALL [WALL ...] [--json]

WALL is NAME:AXIS:SOLID:SIDE:LO:HI, all lengths in metres: the wall's innermost solid particles
sit at AXIS = SOLID (x or y), the fluid is on the SIDE (+ or -) of them, and the fluid particles
counted lie with the other coordinate in [LO, HI] (keep the band away from corners and menisci).
For the quick tube: left:x:-2.5e-5:+:3e-4:1.2e-3 right:x:1.225e-3:-:3e-4:1.2e-3
substrate:y:-2.5e-5:+:3e-4:9e-4 (the substrate's solids move: SOLID is taken from the snapshot's
solid particles nearest the fluid when given as 'auto').

Printed per wall, in units of the lattice spacing L0:
  stand-off   median distance of the first fluid row from the innermost solid row
  spacing     median and 5th percentile of the gaps between neighbours along the first row
  row gaps    distances between the medians of consecutive rows, first rows first
  inside      fluid particles closer than L0/2 to a solid particle (their centre in the solid's
              own lattice cell), anywhere along the wall, not only in the band. A particle at the
              wall face in the hollow between two surface solids is 0.71 L0 from each: outside.
Rows are found by sorting the distances and starting a new row at a jump of more than ROW_JUMP.
"""
import argparse
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from capsph_snapshot import read_state, snapshot_path  # noqa: E402

ROW_JUMP = 0.3  # L0: a lattice row's spread is ~0.1 L0, neighbouring rows stand ~1 L0 apart
ROWS = 4        # the rows reported (deeper rows blur into the bulk)


def read_snapshot(path):
    state = read_state(path)
    fields = {k: state[k] for k in ("x", "y", "kind")}
    time = state["time"]
    spacing = None
    for line in state["parameters"].splitlines():
        if line.split("=")[0].strip() == "spacing":
            spacing = float(line.split("=")[1].split("#")[0])
    return fields, spacing, time


def parse_wall(text):
    name, axis, solid, side, lo, hi = text.split(":")
    if axis not in ("x", "y") or side not in ("+", "-"):
        raise SystemExit(f"wall '{text}': expected NAME:x|y:SOLID|auto:+|-:LO:HI")
    return {"name": name, "axis": axis, "solid": solid, "side": 1 if side == "+" else -1,
            "lo": float(lo), "hi": float(hi)}


def inside_count(fields, spacing):
    """Fluid particles closer than spacing/2 to any solid particle."""
    fluid = fields["kind"] == 0
    fx, fy = fields["x"][fluid], fields["y"][fluid]
    sx, sy = fields["x"][~fluid], fields["y"][~fluid]
    count = 0
    for start in range(0, len(fx), 256):  # blocks keep the distance matrix small
        dx = fx[start:start + 256, None] - sx[None, :]
        dy = fy[start:start + 256, None] - sy[None, :]
        count += int(np.count_nonzero((dx * dx + dy * dy).min(axis=1) < (0.5 * spacing) ** 2))
    return count


def measure(fields, spacing, wall):
    along_axis = "y" if wall["axis"] == "x" else "x"
    fluid = fields["kind"] == 0
    normal = fields[wall["axis"]]
    along = fields[along_axis]
    band = (along >= wall["lo"]) & (along <= wall["hi"])
    if wall["solid"] == "auto":
        # The innermost solid row next to the band: the solids on the fluid's side extreme.
        fluid_side = normal[fluid & band]
        solids = (~fluid) & band
        reference = np.median(fluid_side)
        behind = solids & (wall["side"] * (reference - normal) > 0)
        solid = (normal[behind].max() if wall["side"] > 0 else normal[behind].min())
    else:
        solid = float(wall["solid"])
    distance = wall["side"] * (normal - solid) / spacing
    inside = inside_count(fields, spacing)
    d = np.sort(distance[fluid & band & (distance > -0.5)])
    rows, start = [], 0
    for k in range(1, len(d) + 1):
        if k == len(d) or d[k] - d[k - 1] > ROW_JUMP:
            rows.append(d[start:k])
            start = k
        if len(rows) == ROWS:
            break
    first = rows[0] if rows else np.array([])
    in_first = fluid & band & (distance > -0.5) & (distance <= (first.max() if len(first) else 0))
    gaps = np.diff(np.sort(along[in_first])) / spacing
    medians = [float(np.median(r)) for r in rows]
    return {
        "wall": wall["name"],
        "solid_row": solid,
        "stand_off": medians[0] if medians else float("nan"),
        "first_row_count": int(len(first)),
        "spacing_median": float(np.median(gaps)) if len(gaps) else float("nan"),
        "spacing_p05": float(np.percentile(gaps, 5)) if len(gaps) else float("nan"),
        "row_medians": medians,
        "row_gaps": [b - a for a, b in zip(medians, medians[1:])],
        "inside": inside,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("snapshot")
    ap.add_argument("walls", nargs="+", type=parse_wall)
    ap.add_argument("--json", action="store_true", help="one JSON object per wall")
    args = ap.parse_args()
    path = snapshot_path(args.snapshot)
    fields, spacing, time = read_snapshot(path)
    results = [measure(fields, spacing, w) for w in args.walls]
    if args.json:
        json.dump({"snapshot": path, "time": time, "spacing": spacing, "walls": results},
                  sys.stdout, indent=1)
        print()
        return
    print(f"{path}: t = {time:.6g} s, L0 = {spacing:.6g} m (lengths in L0)")
    for r in results:
        gaps = ", ".join(f"{g:.2f}" for g in r["row_gaps"])
        print(f"  {r['wall']:10s} stand-off {r['stand_off']:.2f}  first row {r['first_row_count']}"
              f" particles, spacing median {r['spacing_median']:.2f} p05 {r['spacing_p05']:.2f}"
              f"  row gaps [{gaps}]  inside {r['inside']}")


if __name__ == "__main__":
    main()
