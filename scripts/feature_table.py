#!/usr/bin/env python3
"""Per-class mean and spread of each signature entry over the real meshes, as a Markdown table.

Input: the CSV of `pcl_grasp_features --manifest MANIFEST` and the manifest itself (to keep only
the scorable rows: quality ok, not ambiguous). The last columns give the separation of the
entry between each pair of the three classes: d' = |m1 - m2| / sqrt((s1^2 + s2^2) / 2).

  build/bin/pcl_grasp_features --manifest ../shared/datasets/manifest.tsv -o features.csv
  python3 scripts/feature_table.py features.csv ../shared/datasets/manifest.tsv
"""
import csv
import math
import sys

CLASSES = ["bottle", "plate", "mug"]
PAIRS = [("bottle", "plate"), ("bottle", "mug"), ("plate", "mug")]


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    features_path, manifest_path = sys.argv[1:]
    with open(manifest_path, newline="") as f:
        manifest = {r["path"]: r for r in csv.DictReader(f, delimiter="\t")}
    with open(features_path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = list(reader)
    entries = header[2:-1]
    by_class = {}
    for row in rows:
        m = manifest.get(row[0])
        if m is None:
            sys.exit(f"feature_table.py: {row[0]} is not in {manifest_path}")
        if m["quality"] != "ok" or m["ambiguous"] == "1":
            continue
        by_class.setdefault(row[1], []).append([float(v) for v in row[2:-1]])
    labels = CLASSES + sorted(set(by_class) - set(CLASSES))

    def stats(label, j):
        values = [r[j] for r in by_class.get(label, [])]
        if not values:
            return float("nan"), float("nan")
        mean = sum(values) / len(values)
        sd = math.sqrt(sum((v - mean) ** 2 for v in values) / max(1, len(values) - 1))
        return mean, sd

    print("| # | entry | " + " | ".join(f"{l} (n={len(by_class.get(l, []))})" for l in labels)
          + " | " + " | ".join(f"d' {a}/{b}" for a, b in PAIRS) + " |")
    print("|---|---|" + "---|" * (len(labels) + len(PAIRS)))
    for j, name in enumerate(entries):
        cells = []
        for label in labels:
            mean, sd = stats(label, j)
            cells.append(f"{mean:.3f} ± {sd:.3f}")
        for a, b in PAIRS:
            (ma, sa), (mb, sb) = stats(a, j), stats(b, j)
            spread = math.sqrt((sa * sa + sb * sb) / 2)
            cells.append(f"{abs(ma - mb) / spread:.1f}" if spread > 0 else "inf")
        print(f"| {j + 1} | {name} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
