#!/usr/bin/python3
"""Draws one particle snapshot: the whole scene and zooms, coloured by kind, density and pressure.

    /usr/bin/python3 scripts/render_particles.py RUN_DIR_OR_SNAPSHOT OUT.png
        [--zoom XMIN,XMAX,YMIN,YMAX] ... [--fields kind rho p vy] [--units mm]

Each --zoom adds a row of panels for that window (metres); the first row is the whole scene.
Particles are drawn as discs of the lattice spacing, so gaps, rails and overlaps show as they are.
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import EllipseCollection  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from capsph_snapshot import read_state, snapshot_path  # noqa: E402


def spacing_of(text):
    for line in text.splitlines():
        if line.split("=")[0].strip() == "spacing":
            return float(line.split("=")[1].split("#")[0])
    raise SystemExit("no spacing in run/parameters")


def draw(path, out, windows, fields=("kind", "rho", "p"), units="mm", title=""):
    """Draws snapshot `path` into `out`: a row of panels (one per field) for the whole scene and
    one more row per window (x0, x1, y0, y1 in metres)."""
    data = read_state(path)
    time, name = data["time"], data["scene_name"]
    spacing = spacing_of(data["parameters"])
    scale = 1e3 if units == "mm" else 1.0
    x, y = data["x"] * scale, data["y"] * scale
    fluid = data["kind"] == 0
    rows = [None] + list(windows)
    nrow, ncol = len(rows), len(fields)
    fig, axes = plt.subplots(nrow, ncol, figsize=(4.6 * ncol, 4.6 * nrow), squeeze=False)
    disc = 0.9 * spacing * scale
    for r, window in enumerate(rows):
        for c, field in enumerate(fields):
            ax = axes[r][c]
            values = data[field].astype(float)
            show = np.ones_like(fluid) if field == "kind" else fluid
            if window is not None:
                x0, x1, y0, y1 = (v * scale for v in window)
                pad = spacing * scale
                inside = (x > x0 - pad) & (x < x1 + pad) & (y > y0 - pad) & (y < y1 + pad)
            else:
                inside = np.ones_like(fluid)
            # Solids grey in the field panels: their values would stretch the fluid's colour range.
            if field != "kind":
                solid = (~fluid) & inside
                ax.add_collection(EllipseCollection(
                    disc, disc, 0, units="xy", offsets=np.c_[x[solid], y[solid]],
                    transOffset=ax.transData, facecolors="0.8", edgecolors="none"))
            sel = show & inside
            coll = EllipseCollection(disc, disc, 0, units="xy", offsets=np.c_[x[sel], y[sel]],
                                     transOffset=ax.transData,
                                     cmap="coolwarm" if field != "kind" else "tab10",
                                     edgecolors="none")
            coll.set_array(values[sel])
            if field == "kind":
                coll.set_clim(0, 9)
            ax.add_collection(coll)
            if field != "kind":
                fig.colorbar(coll, ax=ax, shrink=0.8)
            if window is None:
                ax.set_xlim(x.min() - spacing * scale, x.max() + spacing * scale)
                ax.set_ylim(y.min() - spacing * scale, y.max() + spacing * scale)
            else:
                ax.set_xlim(x0, x1)
                ax.set_ylim(y0, y1)
            ax.set_aspect("equal")
            ax.set_title(f"{field}" + ("" if window is None else " (zoom)"), fontsize=9)
            ax.tick_params(labelsize=7)
    fig.suptitle(title or f"{name}, t = {time * 1e3:.2f} ms ({os.path.basename(path)})",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("snapshot")
    ap.add_argument("out")
    ap.add_argument("--zoom", type=lambda s: [float(v) for v in s.split(",")], action="append",
                    default=[], metavar="XMIN,XMAX,YMIN,YMAX")
    ap.add_argument("--fields", nargs="+", default=["kind", "rho", "p"])
    ap.add_argument("--units", choices=["m", "mm"], default="mm")
    ap.add_argument("--title", default="")
    args = ap.parse_args()
    draw(snapshot_path(args.snapshot), args.out, args.zoom, args.fields, args.units, args.title)


if __name__ == "__main__":
    main()
