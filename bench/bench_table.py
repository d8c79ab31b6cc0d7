#!/usr/bin/python3
"""Markdown table of benchmark results.

Reads any number of Google Benchmark JSON files (--benchmark_out=F --benchmark_out_format=json)
and bench/run_cases.sh files, keeps the best (smallest) time per (benchmark, N, threads) over all
runs and repetitions, and prints one row per key: time per call, the main thread's CPU time per
iteration (untimed set-up included; on 1 thread it leaves out the time the thread waited for a
busy CPU), particle-steps/s (a step or a whole run) or particles/s (one pass), pairs/s and
bytes/particle, with the number of samples the best was taken from.

    /usr/bin/python3 bench/bench_table.py results/*.json > table.md
"""
import argparse
import json
import math
import sys

UNIT_SECONDS = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}


def three_digits(value):
    """value with three significant digits and no exponent: 0.389, 2.25, 101, 4464."""
    if value == 0 or not math.isfinite(value):
        return f"{value:g}"
    decimals = max(0, 2 - math.floor(math.log10(abs(value))))
    return f"{value:.{decimals}f}"


def format_time(seconds):
    for unit, scale in (("s", 1.0), ("ms", 1e-3), ("us", 1e-6)):
        if seconds >= scale:
            return f"{three_digits(seconds / scale)} {unit}"
    return f"{three_digits(seconds / 1e-9)} ns"


def format_rate(value):
    return "—" if value is None else f"{three_digits(value / 1e6)} M"


def samples(paths):
    """(key, seconds, CPU seconds or None, entry) for every iteration entry of every file
    (aggregates left out)."""
    for path in paths:
        with open(path) as f:
            data = json.load(f)
        context_threads = data.get("context", {}).get("kokkos_threads", "?")
        for b in data.get("benchmarks", []):
            if b.get("run_type", "iteration") != "iteration" or b.get("error_occurred"):
                continue
            name = b.get("run_name", b["name"]).split("/")[0]
            threads = str(b.get("kokkos_threads", context_threads))
            particles = int(b.get("particles", 0))
            unit = UNIT_SECONDS[b.get("time_unit", "ns")]
            cpu = b["cpu_time"] * unit if "cpu_time" in b else None
            yield (name, particles, threads), b["real_time"] * unit, cpu, b


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("files", nargs="+", help="Google Benchmark or run_cases.sh JSON files")
    args = parser.parse_args()

    best, count, order = {}, {}, {}
    for key, seconds, cpu, entry in samples(args.files):
        order.setdefault(key[0], len(order))  # benchmarks in the order they first appear
        count[key] = count.get(key, 0) + 1
        if key not in best or seconds < best[key][0]:
            best[key] = (seconds, cpu, entry)
    if not best:
        sys.exit("bench_table.py: no benchmark results in " + ", ".join(args.files))

    print("| benchmark | N | threads | time | CPU (main thread) | particle-steps/s or particles/s "
          "| pairs/s | bytes/particle | best of |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for key in sorted(best, key=lambda k: (order[k[0]], k[1], int(k[2]) if k[2].isdigit() else 0)):
        seconds, cpu, b = best[key]
        rate = b.get("particle-steps/s", b.get("particles/s"))
        bytes_per_particle = b.get("bytes/particle")
        print(f"| {key[0]} | {key[1]} | {key[2]} | {format_time(seconds)} "
              f"| {'—' if cpu is None else format_time(cpu)} "
              f"| {format_rate(rate)} | {format_rate(b.get('pairs/s'))} "
              f"| {'—' if bytes_per_particle is None else f'{bytes_per_particle:.1f}'} "
              f"| {count[key]} |")


if __name__ == "__main__":
    main()
