#!/usr/bin/python3
"""Writes a 2D pack of circular grains as a circle file (x, y, r in metres, one per line).

    /usr/bin/python3 scripts/make_grain_pack.py OUT.csv [--grains 200] [--porosity 0.4]
        [--radius 2e-4] [--height 1.5e-3] [--bottom 0.0] [--spacing 5e-5] [--gap 2.0]
        [--seed 20]

The grains' centres fill a strip [0, width] x [bottom, bottom + height] whose width (a whole
number of spacings) gives the porosity (1 - grain area / strip area); the grains stay gap/2
inside its sides, so a domain periodic in x across the strip sees gaps of at least `gap` across
the period too, and reach up to one radius beyond its bottom and top. Radii are uniform in [0.7, 1.3] x the mean. Centres start on a jittered hexagonal lattice and are relaxed apart
until every pair of grain surfaces is at least `gap` spacings apart (liquid needs about 2 L0 to
pass a throat: it stands about one spacing off each surface). Deterministic for a seed (numpy's PCG64).
"""
import argparse
import math

import numpy as np


def relax(x, y, r, width, y0, y1, gap, iterations=4000):
    """Pushes overlapping pairs (surface distance < gap) apart until none is left."""
    n = len(r)
    for _ in range(iterations):
        dx = x[:, None] - x[None, :]
        dx -= width * np.round(dx / width)  # across the period
        dy = y[:, None] - y[None, :]
        dist = np.hypot(dx, dy) + np.eye(n)
        need = r[:, None] + r[None, :] + gap
        overlap = np.where(np.eye(n, dtype=bool), 0.0, np.clip(need - dist, 0, None))
        # The strip's edges: a grain stays gap/2 inside in x (a scene's circle must lie in the
        # domain, so no grain crosses the period); its centre stays in the strip in y.
        left = np.clip(r + gap / 2 - x, 0, None)
        right = np.clip(x + r + gap / 2 - width, 0, None)
        low = np.clip(y0 - y, 0, None)
        high = np.clip(y - y1, 0, None)
        worst = max(overlap.max(), left.max(), right.max(), low.max(), high.max())
        if worst < 1e-6 * gap:
            return True
        # Each grain moves by half of every overlap it has, along the line of centres.
        x += 0.5 * (overlap * dx / dist).sum(axis=1) + left - right
        y += 0.5 * (overlap * dy / dist).sum(axis=1) + low - high
    return False


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out")
    ap.add_argument("--grains", type=int, default=200)
    ap.add_argument("--porosity", type=float, default=0.4)
    ap.add_argument("--radius", type=float, default=2e-4, help="mean grain radius (m)")
    ap.add_argument("--height", type=float, default=1.5e-3, help="strip height (m)")
    ap.add_argument("--bottom", type=float, default=0.0, help="strip bottom (m)")
    ap.add_argument("--spacing", type=float, default=5e-5, help="lattice spacing L0 (m)")
    ap.add_argument("--gap", type=float, default=2.0, help="smallest surface gap (L0)")
    ap.add_argument("--seed", type=int, default=20)
    args = ap.parse_args()

    rng = np.random.default_rng(args.seed)
    r = args.radius * rng.uniform(0.7, 1.3, args.grains)
    # The width that gives the porosity: sum(pi r^2) = (1 - porosity) width height, rounded to
    # a whole number of spacings (a periodic length must be one).
    width = np.sum(math.pi * r**2) / ((1 - args.porosity) * args.height)
    width = max(1, round(width / args.spacing)) * args.spacing
    # A jittered hexagonal start: rows x cols sites, the first `grains` of a shuffle taken.
    cols = max(1, round(math.sqrt(args.grains * width / (args.height * math.sqrt(3) / 2))))
    rows = math.ceil(args.grains / cols)
    ax, ay = width / cols, args.height / rows
    sites = [((c + 0.5 * (k % 2) + 0.5) * ax, (k + 0.5) * ay) for k in range(rows) for c in range(cols)]
    order = rng.permutation(len(sites))[: args.grains]
    x = np.array([sites[i][0] for i in order]) + rng.uniform(-0.15, 0.15, args.grains) * ax
    y = np.array([sites[i][1] for i in order]) + rng.uniform(-0.15, 0.15, args.grains) * ay
    x %= width
    y0, y1 = args.bottom, args.bottom + args.height
    y += y0
    if not relax(x, y, r, width, y0, y1, args.gap * args.spacing):
        raise SystemExit("the grains do not fit at this porosity and gap: lower --gap or --porosity")
    porosity = 1 - np.sum(math.pi * r**2) / (width * args.height)
    with open(args.out, "w") as f:
        f.write(f"# {args.grains} grains, porosity {porosity:.4f} in [0, {width:.6g}] x "
                f"[{y0:g}, {y1:.6g}] m (periodic in x), radii {r.min():.4g}-{r.max():.4g} m "
                f"(mean {r.mean():.4g}), surface gaps >= {args.gap:g} L0 (L0 = {args.spacing:g} m)\n"
                f"# made by scripts/make_grain_pack.py --grains {args.grains} --porosity "
                f"{args.porosity:g} --radius {args.radius:g} --height {args.height:g} --bottom "
                f"{args.bottom:g} --spacing {args.spacing:g} --gap {args.gap:g} --seed {args.seed}\n")
        f.write("x, y, r\n")
        for xi, yi, ri in zip(x, y, r):
            f.write(f"{xi:.7e}, {yi:.7e}, {ri:.7e}\n")
    print(f"{args.out}: {args.grains} grains, porosity {porosity:.4f}, strip {width:.6g} x "
          f"{args.height:.6g} m ({width / args.spacing:.0f} x {args.height / args.spacing:.0f} L0), "
          f"mean radius {r.mean() / args.spacing:.2f} L0")


if __name__ == "__main__":
    main()
