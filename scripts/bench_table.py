#!/usr/bin/env python3
"""Turns Google Benchmark JSON files into the Markdown table of benchmarks/README.md.

Per benchmark family: the median time at each size, and the exponent k of time ~ n^k fitted by least
squares on log-log over the sizes >= 10k (below that, fixed costs dominate). Benchmarks without a
size argument (constant-time stages, e.g. one classifier prediction) go into a second table of
their median times in microseconds.

--cpu uses the CPU time instead of the wall time (for single-threaded benchmarks on a loaded
machine, where the wall time also counts the time spent waiting for a core).
--ratio NUM:DEN (repeatable) also prints, after the table, a table of the time ratio NUM / DEN of
two benchmark families at each size both have, e.g.
  bench_table.py --ratio BM_ShapeSignatureEstimation/cylinder:BM_PclEsf bench_features.json
A '*' in NUM matches any part of a family name and stands for the same part in DEN:
  --ratio 'BM_Pipeline/target/*:BM_PclEsf/*' pairs BM_Pipeline/target/mug with BM_PclEsf/mug, ...
--by-file prints one section per JSON file ("### bench_<module>"), each with its own tables and
the ratios whose two families it holds.
--target-time 'GLOB@SIZE<=MS', --target-ratio 'NUM:DEN@SIZE<=MAX' and --max-exponent-excess X add a
"Targets" list saying, from the same numbers, whether each target is met; the last flags every
family whose exponent exceeds that of n log n over the same sizes by more than X (except those
matching an --exponent-exclude GLOB, e.g. the peers 'BM_Pcl*').
--update-readme PATH writes the output (with a "Measured ..." line from the JSON context) into
PATH between the lines '<!-- bench_table:begin -->' and '<!-- bench_table:end -->', replacing what
was there, and also prints it."""
import argparse
import fnmatch
import json
import math
import re
import sys
from collections import OrderedDict

BEGIN_MARKER = "<!-- bench_table:begin -->"
END_MARKER = "<!-- bench_table:end -->"
UNITS_MS = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}
# Suffixes Google Benchmark appends to a run's name for per-benchmark settings.
SETTING_SUFFIX = re.compile(
    r"/(?:(?:iterations|repeats|min_time|min_warmup_time|threads):[^/]*|real_time|manual_time"
    r"|process_time)")


class Module:
    """The rows of one JSON file: sized families, constant-time benchmarks, run context."""

    def __init__(self, path):
        self.path = path
        self.name = re.sub(r"\.json$", "", path.rsplit("/", 1)[-1])
        self.sized = OrderedDict()
        self.constant = OrderedDict()
        self.context = {}
        self.wall_over_cpu = []


def load_module(path, time_key):
    module = Module(path)
    with open(path) as f:
        data = json.load(f)
    module.context = data.get("context", {})
    for b in data["benchmarks"]:
        if b.get("error_occurred"):
            continue
        if b.get("aggregate_name", "median") != "median":
            continue
        name = b["run_name"] if "run_name" in b else re.sub(r"_median$", "", b["name"])
        name = SETTING_SUFFIX.sub("", name)
        ms = b[time_key] * UNITS_MS[b["time_unit"]]
        if b.get("cpu_time", 0) > 0 and b.get("real_time", 0) > 0:
            module.wall_over_cpu.append(b["real_time"] / b["cpu_time"])
        family, _, size = name.rpartition("/")
        if family and size.isdigit():
            module.sized.setdefault(family, OrderedDict())[int(size)] = ms
        else:
            module.constant[name] = ms
    for family in module.sized:
        module.sized[family] = OrderedDict(sorted(module.sized[family].items()))
    return module


def load(paths, time_key="real_time"):
    """Every sized family of every file, merged (the first file wins on a name clash)."""
    rows = OrderedDict()
    for path in paths:
        for family, points in load_module(path, time_key).sized.items():
            rows.setdefault(family, points)
    return rows


def fit_exponent(points):
    xs = [(math.log(n), math.log(t)) for n, t in points.items() if n >= 10000 and t > 0]
    if len(xs) < 2:
        return float("nan")
    mx = sum(x for x, _ in xs) / len(xs)
    my = sum(y for _, y in xs) / len(xs)
    sxx = sum((x - mx) ** 2 for x, _ in xs)
    return sum((x - mx) * (y - my) for x, y in xs) / sxx


def exponent(points):
    return fit_exponent(points)


def nlogn_exponent(points):
    """The exponent the same fit gives for a time exactly proportional to n log n."""
    return fit_exponent(OrderedDict((n, n * math.log(n)) for n in points))


def fmt_exponent(k):
    return "" if math.isnan(k) else f"{k:.2f}"


def size_table(rows):
    sizes = sorted({n for r in rows.values() for n in r})
    out = ["| benchmark | " + " | ".join(f"{n:,}" for n in sizes) + " | exponent |",
           "| --- | " + " | ".join("---:" for _ in sizes) + " | ---: |"]
    for family, points in rows.items():
        cells = [f"{points[n]:.3g}" if n in points else "" for n in sizes]
        out.append(f"| {family} | " + " | ".join(cells) + f" | {fmt_exponent(exponent(points))} |")
    return out


def constant_table(constant):
    out = ["| benchmark (no size) | median (µs) |", "| --- | ---: |"]
    for name, ms in constant.items():
        out.append(f"| {name} | {1000.0 * ms:.3g} |")
    return out


def glob_regex(pattern):
    return re.compile("^" + "(.+?)".join(re.escape(p) for p in pattern.split("*")) + "$")


def expand_pair(spec, rows):
    """The (NUM, DEN) family pairs of a NUM:DEN spec present in rows; None if malformed."""
    num, sep, den = spec.partition(":")
    if not sep or not num or not den:
        return None
    if "*" not in num:
        return [(num, den)] if num in rows and den in rows else []
    regex = glob_regex(num)
    pairs = []
    for family in rows:
        m = regex.match(family)
        if not m:
            continue
        parts = iter(m.groups())
        target = re.sub(r"\*", lambda _: next(parts, ""), den)
        if target in rows:
            pairs.append((family, target))
    return pairs


def ratio_table(rows, pairs):
    """The time ratio of each NUM / DEN pair of families at each size (blank where one is
    missing)."""
    sizes = sorted({n for a, b in pairs for n in rows[a] if n in rows[b]})
    out = ["| ratio | " + " | ".join(f"{n:,}" for n in sizes) + " |",
           "| --- | " + " | ".join("---:" for _ in sizes) + " |"]
    for num, den in pairs:
        cells = [f"{rows[num][n] / rows[den][n]:.3g}" if n in rows[num] and n in rows[den] else ""
                 for n in sizes]
        out.append(f"| {num} / {den} | " + " | ".join(cells) + " |")
    return out


def parse_limit(spec, option):
    m = re.match(r"^(.+)@(\d+)<=([0-9.eE+-]+)$", spec)
    if not m:
        sys.exit(f"bench_table.py: error: {option} {spec}: expected PATTERN@SIZE<=VALUE")
    return m.group(1), int(m.group(2)), float(m.group(3))


def targets(rows, args):
    out = []
    for spec in args.target_time:
        pattern, size, limit = parse_limit(spec, "--target-time")
        matched = [f for f in rows if fnmatch.fnmatchcase(f, pattern) and size in rows[f]]
        if not matched:
            out.append(f"- {pattern} at {size:,} points <= {limit:g} ms: no data")
            continue
        cells = ", ".join(f"{f} {rows[f][size]:.3g} ms" for f in matched)
        met = all(rows[f][size] <= limit for f in matched)
        out.append(f"- {pattern} at {size:,} points <= {limit:g} ms: "
                   f"**{'met' if met else 'not met'}** ({cells})")
    for spec in args.target_ratio:
        pair_spec, size, limit = parse_limit(spec, "--target-ratio")
        pairs = expand_pair(pair_spec, rows)
        if pairs is None:
            sys.exit(f"bench_table.py: error: --target-ratio {spec}: expected NUM:DEN@SIZE<=MAX")
        pairs = [(a, b) for a, b in pairs if size in rows[a] and size in rows[b]]
        if not pairs:
            out.append(f"- {pair_spec} at {size:,} points <= {limit:g}: no data")
            continue
        values = [(a, b, rows[a][size] / rows[b][size]) for a, b in pairs]
        cells = ", ".join(f"{a} / {b} {r:.3g} ({1 / r:.2g}x)" for a, b, r in values)
        met = all(r <= limit for _, _, r in values)
        meaning = (f"at least {1 / limit:.2g}x faster" if limit < 1
                   else f"at most {100 * (limit - 1):.3g}% slower")
        out.append(f"- {pair_spec} at {size:,} points <= {limit:g} ({meaning}): "
                   f"**{'met' if met else 'not met'}** ({cells})")
    if args.max_exponent_excess is not None:
        worse = []
        for family, points in rows.items():
            if any(fnmatch.fnmatchcase(family, g) for g in args.exponent_exclude):
                continue
            k, ref = exponent(points), nlogn_exponent(points)
            if not math.isnan(k) and k > ref + args.max_exponent_excess:
                worse.append(f"{family} {k:.2f} (n log n: {ref:.2f})")
        verdict = "met" if not worse else "not met"
        detail = "every fitted exponent is within it" if not worse else "; ".join(worse)
        left_out = (", not counting " + ", ".join(args.exponent_exclude)
                    if args.exponent_exclude else "")
        out.append(f"- no stage worse than O(n log n) (fitted exponent at most n log n's over the "
                   f"same sizes + {args.max_exponent_excess:g}{left_out}): **{verdict}** "
                   f"({detail})")
    return out


def context_line(modules):
    dates = sorted(m.context.get("date", "") for m in modules if m.context.get("date"))
    loads = [m.context.get("load_avg") for m in modules if m.context.get("load_avg")]
    first = modules[0].context if modules else {}
    line = "Measured"
    if dates:
        line += f" {dates[0]} to {dates[-1]}" if dates[0] != dates[-1] else f" {dates[0]}"
    if first.get("host_name"):
        line += f" on {first['host_name']}"
    if first.get("num_cpus"):
        line += f" ({first['num_cpus']} CPUs at {first.get('mhz_per_cpu', '?')} MHz)"
    if loads:
        peak = max(max(l) for l in loads)
        line += f"; load average at the start of each binary up to {peak:.2f}"
    ratios = sorted(r for m in modules for r in m.wall_over_cpu)
    if ratios:
        median = ratios[len(ratios) // 2]
        # Single-threaded benchmarks: wall time = CPU time on an idle core.
        line += (f"; wall / CPU time median {median:.2f}, up to {ratios[-1]:.2f} " +
                 ("(**measured on a loaded machine**: the CPU times are inflated too, by shared "
                  "caches and memory bandwidth; re-run on a quiet one before quoting them)"
                  if median > 1.1 or ratios[-1] > 1.5 else "(a quiet machine)"))
    return line + "."


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("json", nargs="+", help="Google Benchmark --benchmark_out JSON files")
    parser.add_argument("--ratio", action="append", default=[], metavar="NUM:DEN",
                        help="also print the time ratio of two benchmark families per size "
                             "('*' in NUM matches, and stands for the same in DEN)")
    parser.add_argument("--skip-missing-ratios", action="store_true",
                        help="leave out a --ratio whose families are not in the files (instead "
                             "of an error)")
    parser.add_argument("--cpu", action="store_true",
                        help="use cpu_time instead of real_time (single-threaded, loaded machine)")
    parser.add_argument("--by-file", action="store_true",
                        help="one section per JSON file, each with its tables and ratios")
    parser.add_argument("--target-time", action="append", default=[], metavar="GLOB@SIZE<=MS",
                        help="a target: every family matching GLOB at SIZE points within MS ms")
    parser.add_argument("--target-ratio", action="append", default=[],
                        metavar="NUM:DEN@SIZE<=MAX", help="a target: the ratio at SIZE within MAX")
    parser.add_argument("--max-exponent-excess", type=float, metavar="X",
                        help="a target: no exponent above n log n's over the same sizes + X")
    parser.add_argument("--exponent-exclude", action="append", default=[], metavar="GLOB",
                        help="families --max-exponent-excess leaves out (e.g. peers)")
    parser.add_argument("--note", action="append", default=[],
                        help="a line printed after the 'Measured ...' line (with --update-readme)")
    parser.add_argument("--update-readme", metavar="PATH",
                        help="write the output between the bench_table markers of PATH")
    args = parser.parse_args()

    time_key = "cpu_time" if args.cpu else "real_time"
    modules = [load_module(path, time_key) for path in args.json]
    merged = OrderedDict()
    for m in modules:
        for family, points in m.sized.items():
            merged.setdefault(family, points)
    pairs_per_spec = []
    for spec in args.ratio:
        pairs = expand_pair(spec, merged)
        if pairs == [] and args.skip_missing_ratios:
            continue
        if not pairs:
            sys.exit(f"bench_table.py: error: --ratio {spec}: expected NUM:DEN, two of: "
                     + ", ".join(merged))
        pairs_per_spec.extend(pairs)

    out = []
    if args.update_readme:
        out += [context_line(modules) + (" Times: CPU." if args.cpu else " Times: wall clock.")]
        out += [line for line in args.note]
        out.append("")
    sections = ([(m.name, m.sized, m.constant) for m in modules] if args.by_file else
                [(None, merged, OrderedDict((k, v) for m in modules for k, v in m.constant.items()))])
    for title, sized, constant in sections:
        if title:
            out += [f"### {title}", ""]
        if sized:
            out += size_table(sized) + [""]
        if constant:
            out += constant_table(constant) + [""]
        pairs = [(a, b) for a, b in pairs_per_spec if a in sized and b in sized]
        if pairs:
            out += ratio_table(sized, pairs) + [""]
    goals = targets(merged, args)
    if goals:
        out += (["### Targets", ""] if args.by_file else []) + goals + [""]
    while out and out[-1] == "":
        out.pop()
    text = "\n".join(out) + "\n"
    sys.stdout.write(text)

    if args.update_readme:
        with open(args.update_readme) as f:
            readme = f.read()
        begin, end = readme.find(BEGIN_MARKER), readme.find(END_MARKER)
        if begin < 0 or end < begin:
            sys.exit(f"bench_table.py: error: {args.update_readme}: no '{BEGIN_MARKER}' ... "
                     f"'{END_MARKER}' lines to write between")
        readme = (readme[:begin + len(BEGIN_MARKER)] + "\n\n" + text + "\n" + readme[end:])
        with open(args.update_readme, "w") as f:
            f.write(readme)


if __name__ == "__main__":
    main()
