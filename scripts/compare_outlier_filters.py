#!/usr/bin/env python3
"""Compares the voxel-neighbour outlier removal with pcl::StatisticalOutlierRemoval on real views.

Runs, through the built apps, on every file of the given dataset folders (each with a
manifest.tsv; /work/shared/datasets/real_segments and real_views):
  pcl_grasp_filter FILE --voxel LEAF                      -> the voxelised view
  pcl_grasp_filter VOX --remove-outliers (mean_k 20, 2 sd) -> SOR's output
  pcl_grasp_filter VOX --neighbour-outliers LEAF,MIN       -> ours, for every MIN asked for
and prints, per dataset and MIN, the points each removed, how many of SOR's removed points ours
removes too, the handle value (pcl_grasp_features, entry 'handle' of the signature) of the views
whose manifest note names a tea canister, and how many classes pcl_grasp_classify gives differently
when the shipped pipeline.yaml's filters are voxel grid + SOR or voxel grid + ours.

  scripts/compare_outlier_filters.py --build-dir build \\
      /work/shared/datasets/real_segments /work/shared/datasets/real_views --min 4 5 6
"""
import argparse
import csv
import json
import os
import struct
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(command):
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit("failed: %s\n%s" % (" ".join(command), result.stderr.strip()))
    return result.stdout


def read_pcd_points(path):
    """The x, y, z of a binary PCD as a set of tuples (the voxel grid leaves no duplicates)."""
    with open(path, "rb") as f:
        header = {}
        while True:
            line = f.readline().decode("ascii").strip()
            key, _, value = line.partition(" ")
            header[key] = value.split()
            if key == "DATA":
                break
        data = f.read()
    if header["DATA"][0] != "binary":
        sys.exit("%s: expected a binary PCD" % path)
    fields, sizes = header["FIELDS"], [int(s) for s in header["SIZE"]]
    counts = [int(c) for c in header.get("COUNT", ["1"] * len(fields))]
    offsets, offset = {}, 0
    for name, size, count in zip(fields, sizes, counts):
        offsets[name] = offset
        offset += size * count
    points = int(header["POINTS"][0])
    result = set()
    for i in range(points):
        base = i * offset
        result.add(tuple(struct.unpack_from("<f", data, base + offsets[axis])[0] for axis in "xyz"))
    return result


def manifest_rows(folder):
    with open(os.path.join(folder, "manifest.tsv")) as f:
        return list(csv.DictReader(f, delimiter="\t"))


def pipeline_config(path, filters_yaml):
    """The shipped pipeline.yaml with its filters: list replaced and model: made absolute."""
    shipped = os.path.join(ROOT, "models", "default", "pipeline.yaml")
    lines = open(shipped).read().splitlines()
    out, skipping = [], False
    for line in lines:
        if line.startswith("filters:"):
            out.append(filters_yaml.rstrip())
            skipping = True
            continue
        if skipping and (line.startswith(" ") or line.startswith("#") or not line.strip()):
            continue
        skipping = False
        if line.startswith("model:"):
            line = "model: " + os.path.join(ROOT, "models", "default")
        out.append(line)
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


def classify(build_dir, config, files):
    output = run([os.path.join(build_dir, "bin", "pcl_grasp_classify"), "--config", config, "-q"]
                 + files)
    labels = {}
    for line in output.splitlines():
        if line.strip():
            record = json.loads(line)
            labels[record["file"]] = record.get("class", record.get("label"))
    return labels


def handle_value(build_dir, pcd):
    rows = list(csv.reader(run([os.path.join(build_dir, "bin", "pcl_grasp_features"), pcd])
                           .splitlines()))
    column = [i for i, name in enumerate(rows[0]) if "handle" in name][0]
    return rows[0][column], float(rows[1][column])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folders", nargs="+", help="dataset folders with a manifest.tsv")
    parser.add_argument("--build-dir", default=os.path.join(ROOT, "build"))
    parser.add_argument("--leaf", type=float, default=0.003, help="voxel leaf and cell size (m)")
    parser.add_argument("--min", type=int, nargs="+", default=[5], help="min_block_points values")
    parser.add_argument("--no-classify", action="store_true", help="skip pcl_grasp_classify")
    args = parser.parse_args()
    filter_app = os.path.join(args.build_dir, "bin", "pcl_grasp_filter")

    with tempfile.TemporaryDirectory() as tmp:
        for folder in args.folders:
            rows = manifest_rows(folder)
            totals = {"voxelised": 0, "sor": 0}
            ours = {m: {"removed": 0, "also_sor": 0} for m in args.min}
            tea = []
            for row in rows:
                path = os.path.join(folder, row["file"])
                vox, sor = os.path.join(tmp, "vox.pcd"), os.path.join(tmp, "sor.pcd")
                run([filter_app, path, "--voxel", str(args.leaf), "-o", vox])
                run([filter_app, vox, "--remove-outliers", "-o", sor])
                vox_points, sor_points = read_pcd_points(vox), read_pcd_points(sor)
                sor_removed = vox_points - sor_points
                totals["voxelised"] += len(vox_points)
                totals["sor"] += len(sor_removed)
                is_tea = "tea canister" in row.get("note", "")
                if is_tea:
                    tea.append((row["file"], "sor", handle_value(args.build_dir, sor)))
                for m in args.min:
                    mine = os.path.join(tmp, "ours.pcd")
                    run([filter_app, vox, "--neighbour-outliers", "%g,%d" % (args.leaf, m),
                         "-o", mine])
                    removed = vox_points - read_pcd_points(mine)
                    ours[m]["removed"] += len(removed)
                    ours[m]["also_sor"] += len(removed & sor_removed)
                    if is_tea:
                        tea.append((row["file"], "ours min %d" % m,
                                    handle_value(args.build_dir, mine)))

            print("## %s (%d files, %d points after the %g m voxel grid)" %
                  (folder, len(rows), totals["voxelised"], args.leaf))
            print("| filter | removed | % of points | of SOR's removed, also removed |")
            print("| --- | --- | --- | --- |")
            print("| SOR mean_k 20, 2 sd | %d | %.2f%% | - |" %
                  (totals["sor"], 100.0 * totals["sor"] / totals["voxelised"]))
            for m in args.min:
                print("| ours, cell %g m, min %d | %d | %.2f%% | %d (%.1f%%) |" %
                      (args.leaf, m, ours[m]["removed"],
                       100.0 * ours[m]["removed"] / totals["voxelised"], ours[m]["also_sor"],
                       100.0 * ours[m]["also_sor"] / max(1, totals["sor"])))
            for file, which, (entry, value) in tea:
                print("tea canister %s, %s: %s = %.4f" % (file, which, entry, value))

            if args.no_classify:
                continue
            files = [os.path.join(folder, row["file"]) for row in rows]
            sor_config = os.path.join(tmp, "sor.yaml")
            pipeline_config(sor_config, "filters:\n  - {type: voxel_grid, leaf_size_m: %g}\n"
                            "  - {type: outlier_removal, mean_k: 20, stddev_multiplier: 2.0}\n" %
                            args.leaf)
            sor_labels = classify(args.build_dir, sor_config, files)
            for m in args.min:
                ours_config = os.path.join(tmp, "ours.yaml")
                pipeline_config(ours_config,
                                "filters:\n  - {type: voxel_grid, leaf_size_m: %g}\n"
                                "  - {type: voxel_neighbour_outlier_removal, cell_size_m: %g, "
                                "min_block_points: %d}\n" % (args.leaf, args.leaf, m))
                ours_labels = classify(args.build_dir, ours_config, files)
                changed = [(os.path.basename(f), sor_labels.get(f), ours_labels.get(f))
                           for f in files if sor_labels.get(f) != ours_labels.get(f)]
                print("classes, min %d: %d of %d differ from SOR's%s" %
                      (m, len(changed), len(files),
                       "".join("\n  %s: %s -> %s" % c for c in changed)))
            print()


if __name__ == "__main__":
    main()
