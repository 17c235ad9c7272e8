#!/usr/bin/env python3
"""Turns Google Benchmark JSON files into the Markdown table of benchmarks/README.md.

Per benchmark family: the median time at each size, and the exponent k of time ~ n^k fitted by least
squares on log-log over the sizes >= 10k (below that, fixed costs dominate).

--cpu uses the CPU time instead of the wall time (for single-threaded benchmarks on a loaded
machine, where the wall time also counts the time spent waiting for a core).
--ratio NUM:DEN (repeatable) also prints, after the table, a table of the time ratio NUM / DEN of
two benchmark families at each size both have, e.g.
  bench_table.py --ratio BM_ShapeSignatureEstimation/cylinder:BM_PclEsf bench_features.json"""
import argparse
import json
import math
import re
import sys
from collections import OrderedDict


def load(paths, time_key="real_time"):
    rows = OrderedDict()
    for path in paths:
        with open(path) as f:
            data = json.load(f)
        for b in data["benchmarks"]:
            if b.get("aggregate_name", "median") != "median":
                continue
            name = re.sub(r"_median$", "", b["run_name"] if "run_name" in b else b["name"])
            family, _, size = name.rpartition("/")
            if not size.isdigit():
                continue
            unit = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b["time_unit"]]
            rows.setdefault(family, OrderedDict())[int(size)] = b[time_key] * unit
    return rows


def exponent(points):
    xs = [(math.log(n), math.log(t)) for n, t in points.items() if n >= 10000 and t > 0]
    if len(xs) < 2:
        return float("nan")
    mx = sum(x for x, _ in xs) / len(xs)
    my = sum(y for _, y in xs) / len(xs)
    sxx = sum((x - mx) ** 2 for x, _ in xs)
    return sum((x - mx) * (y - my) for x, y in xs) / sxx


def ratio_table(rows, ratios, sizes):
    """The time ratio of each NUM:DEN pair of families at each size (blank where one is missing)."""
    pairs = []
    for spec in ratios:
        num, sep, den = spec.partition(":")
        if not sep or num not in rows or den not in rows:
            sys.exit(f"bench_table.py: error: --ratio {spec}: expected NUM:DEN, two of: "
                     + ", ".join(rows))
        pairs.append((num, den))
    sizes = [n for n in sizes if any(n in rows[a] and n in rows[b] for a, b in pairs)]
    print("| ratio | " + " | ".join(f"{n:,}" for n in sizes) + " |")
    print("| --- | " + " | ".join("---:" for _ in sizes) + " |")
    for num, den in pairs:
        cells = [f"{rows[num][n] / rows[den][n]:.3g}" if n in rows[num] and n in rows[den] else ""
                 for n in sizes]
        print(f"| {num} / {den} | " + " | ".join(cells) + " |")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("json", nargs="+", help="Google Benchmark --benchmark_out JSON files")
    parser.add_argument("--ratio", action="append", default=[], metavar="NUM:DEN",
                        help="also print the time ratio of two benchmark families per size")
    parser.add_argument("--cpu", action="store_true",
                        help="use cpu_time instead of real_time (single-threaded, loaded machine)")
    args = parser.parse_args()
    rows = load(args.json, "cpu_time" if args.cpu else "real_time")
    sizes = sorted({n for r in rows.values() for n in r})
    print("| benchmark | " + " | ".join(f"{n:,}" for n in sizes) + " | exponent |")
    print("| --- | " + " | ".join("---:" for _ in sizes) + " | ---: |")
    for family, points in rows.items():
        cells = [f"{points[n]:.3g}" if n in points else "" for n in sizes]
        print(f"| {family} | " + " | ".join(cells) + f" | {exponent(points):.2f} |")
    if args.ratio:
        print()
        ratio_table(rows, args.ratio, sizes)


if __name__ == "__main__":
    main()
