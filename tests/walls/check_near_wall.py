#!/usr/bin/python3
"""Checks the near-wall structure of a relaxed tube (docs/walls.md) and the wall physics its run
record states.

    check_near_wall.py RUN_DIR MODEL EXPECT   (EXPECT: clean | skin)

clean: the criteria a wall the liquid touches must meet, in units of L0 (the lattice spacing) --
the first fluid row stands 0.8-1.1 from the innermost solid row (a lattice row stands 1.0 from
the next), the gaps between its neighbours along the wall have a median and 5th percentile
within 20 % of 1, no two of the first four rows are more than 1.3 apart, and no fluid particle
is beyond a wall face. skin: the collapsed first row of the repulsive wall model, which the
criteria must catch: it stands more than 1.2 off the solid with neighbours closer than 0.7.
MODEL: the [boundary] model the run's record must state, with the density summation it implies.
"""
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
import near_wall_layers  # noqa: E402

# The quick tube's walls (cases/tube_quick.toml): the innermost solid columns at x = -L0/2 and
# 1.2 mm + L0/2, the substrate's top row found from the snapshot; bands 6 L0 and more from the
# corners and the meniscus.
WALLS = ["left:x:-2.5e-5:+:3e-4:1.2e-3", "right:x:1.225e-3:-:3e-4:1.2e-3",
         "substrate:y:auto:+:3e-4:9e-4"]


def main():
    run, model, expect = sys.argv[1], sys.argv[2], sys.argv[3]
    failures = []
    record = open(os.path.join(run, "run.toml")).read()
    summation = "fluid_only" if model == "repulsive" else "all"
    for pattern in (rf'model = \\"{model}\\"', rf'density_summation = \\"{summation}\\"'):
        if not re.search(pattern, record):
            failures.append(f"run.toml does not record {pattern!r}")
    fields, spacing, time = near_wall_layers.read_snapshot(near_wall_layers.snapshot_path(run))
    for text in WALLS:
        r = near_wall_layers.measure(fields, spacing, near_wall_layers.parse_wall(text))
        print(f"{r['wall']}: stand-off {r['stand_off']:.3f}, spacing median "
              f"{r['spacing_median']:.3f} p05 {r['spacing_p05']:.3f}, row gaps "
              f"{[round(g, 3) for g in r['row_gaps']]}, inside {r['inside']} (L0, t = {time:.4g} s)")
        if expect == "clean":
            checks = [(0.8 <= r["stand_off"] <= 1.1, "stand-off outside [0.8, 1.1]"),
                      (abs(r["spacing_median"] - 1) <= 0.2, "spacing median off by > 20 %"),
                      (abs(r["spacing_p05"] - 1) <= 0.2, "spacing 5th percentile off by > 20 %"),
                      (len(r["row_gaps"]) == 3 and max(r["row_gaps"]) <= 1.3,
                       "a row gap above 1.3 (or fewer than four rows)"),
                      (r["inside"] == 0, "fluid beyond the wall face")]
        else:
            checks = [(r["stand_off"] > 1.2, "no skin: stand-off <= 1.2"),
                      (r["spacing_median"] < 0.7, "no skin: spacing median >= 0.7")]
        failures += [f"{r['wall']}: {what}" for ok, what in checks if not ok]
    for f in failures:
        print("FAIL", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
