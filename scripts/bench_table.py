#!/usr/bin/env python3
"""Turns Google Benchmark JSON files into the Markdown table of benchmarks/README.md.

Per benchmark family: the median time at each size, and the exponent k of time ~ n^k fitted by least
squares on log-log over the sizes >= 10k (below that, fixed costs dominate)."""
import json
import math
import re
import sys
from collections import OrderedDict


def load(paths):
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
            rows.setdefault(family, OrderedDict())[int(size)] = b["real_time"] * unit
    return rows


def exponent(points):
    xs = [(math.log(n), math.log(t)) for n, t in points.items() if n >= 10000 and t > 0]
    if len(xs) < 2:
        return float("nan")
    mx = sum(x for x, _ in xs) / len(xs)
    my = sum(y for _, y in xs) / len(xs)
    sxx = sum((x - mx) ** 2 for x, _ in xs)
    return sum((x - mx) * (y - my) for x, y in xs) / sxx


def main():
    rows = load(sys.argv[1:])
    sizes = sorted({n for r in rows.values() for n in r})
    print("| benchmark | " + " | ".join(f"{n:,}" for n in sizes) + " | exponent |")
    print("| --- | " + " | ".join("---:" for _ in sizes) + " | ---: |")
    for family, points in rows.items():
        cells = [f"{points[n]:.3g}" if n in points else "" for n in sizes]
        print(f"| {family} | " + " | ".join(cells) + f" | {exponent(points):.2f} |")


if __name__ == "__main__":
    main()
