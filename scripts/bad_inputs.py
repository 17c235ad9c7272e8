#!/usr/bin/env python3
"""Runs pcl_grasp_classify on a table of bad inputs and checks that each one is a clean error.

Builds, in a temporary folder, one input per class of problem and per format where it applies
(truncated, lying header, garbage, huge counts, NaN/Inf, empty, degenerate, corrupt model bundle,
bad configuration, missing file / a folder), runs <build-dir>/bin/pcl_grasp_classify -q on each
(with --model or --config for the bundle and configuration cases) and checks:
  - exit code exactly 1,
  - exactly one line on stderr ("pcl_grasp_classify: error: ..."; the totals line the app prints
    after a run over files, "N files, 0 ok, N failed", is not counted) that names the file (or
    the configuration key),
  - no sanitizer, abort or signal output,
  - no hang: a case still running after 120 s is killed and fails. Times are reported, not
    judged (a loaded machine or a sanitizer build is several times slower).
A few inputs are not errors but must be read (points with an Inf coordinate are dropped); they are
checked for exit code 0 and a warning instead. Exits 1 listing the failures, 0 otherwise.

--markdown FILE rewrites the part of FILE between '<!-- bad-inputs:begin -->' and
'<!-- bad-inputs:end -->' with the table (class | input | error message, paths relative to the
temporary folder). --check only checks (the default when --markdown is not given). --keep DIR
writes the inputs into DIR and leaves them there, to reproduce a failure by hand.
Python 3 standard library only."""
import argparse
import array
import math
import os
import random
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import time

BEGIN_MARKER = "<!-- bad-inputs:begin -->"
END_MARKER = "<!-- bad-inputs:end -->"
APP = "pcl_grasp_classify"
KILL_AFTER_S = 120.0
REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TOTALS_LINE = re.compile(r"^%s: \d+ (files|frames), \d+ ok, \d+ failed(; .*)?$" % APP)
CRASH_PATTERNS = ("Sanitizer", "runtime error:", "terminate called", "Aborted", "core dumped",
                  "Segmentation fault", "stack-overflow", "std::bad_alloc", "Assertion")


class Case:
    """One input: the arguments given to the app, and what the error line must name."""

    def __init__(self, group, label, args, names, expect_ok=False, warning=None):
        self.group = group
        self.label = label
        self.args = args
        self.names = names
        self.expect_ok = expect_ok
        self.warning = warning
        self.status = None
        self.seconds = 0.0
        self.stdout = ""
        self.stderr = ""
        self.problems = []


# --- geometry ---------------------------------------------------------------------------------

def cylinder_points(n, radius=0.035, height=0.2, seed=1):
    """n points on the side and the top/bottom discs of a closed cylinder (a bottle-like can)."""
    rng = random.Random(seed)
    points = []
    for _ in range(n):
        u = rng.random()
        a = rng.uniform(0.0, 2.0 * math.pi)
        if u < 0.8:
            points.append((radius * math.cos(a), radius * math.sin(a), rng.uniform(0, height)))
        else:
            r = radius * math.sqrt(rng.random())
            points.append((r * math.cos(a), r * math.sin(a), 0.0 if u < 0.9 else height))
    return points


def cylinder_mesh(segments=32, radius=0.035, height=0.2):
    """A closed cylinder: vertices and triangles."""
    vertices = []
    for z in (0.0, height):
        for k in range(segments):
            a = 2.0 * math.pi * k / segments
            vertices.append((radius * math.cos(a), radius * math.sin(a), z))
    vertices += [(0.0, 0.0, 0.0), (0.0, 0.0, height)]
    bottom, top = 2 * segments, 2 * segments + 1
    triangles = []
    for k in range(segments):
        j = (k + 1) % segments
        triangles += [(k, j, segments + j), (k, segments + j, segments + k)]
        triangles += [(bottom, j, k), (top, segments + k, segments + j)]
    return vertices, triangles


# --- writers ----------------------------------------------------------------------------------

def pcd_header(n, encoding, points=None, viewpoint="0 0 0 1 0 0 0"):
    points = n if points is None else points
    return ("# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
            "WIDTH %d\nHEIGHT 1\nVIEWPOINT %s\nPOINTS %d\nDATA %s\n"
            % (points, viewpoint, points, encoding)).encode()


def pcd_ascii(points, declared=None, viewpoint="0 0 0 1 0 0 0"):
    body = "".join("%r %r %r\n" % p for p in points).encode()
    return pcd_header(len(points), "ascii", declared, viewpoint) + body


def pcd_binary(points, declared=None):
    return pcd_header(len(points), "binary", declared) + b"".join(
        struct.pack("<3f", *p) for p in points)


def pcd_organized(width, height, points):
    """A binary organized PCD (x y z), points row-major, NaN allowed."""
    header = ("# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
              "WIDTH %d\nHEIGHT %d\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS %d\nDATA binary\n"
              % (width, height, width * height)).encode()
    return header + array.array("f", [v for p in points for v in p]).tobytes()


def kinect_table(width=160, height=120, objects=False):
    """A camera-frame frame of a table 0.6 m away seen as a Kinect sees one (normal (0, -0.82,
    -0.57), +Y down), optionally with a box standing on it; f = 1.64 width."""
    f = 1.64 * width
    points = []
    for v in range(height):
        for u in range(width):
            a, b = (u - 0.5 * width) / f, (v - 0.5 * height) / f
            depth = 0.6 / (0.57 + 0.82 * b) if 0.57 + 0.82 * b > 0.05 else float("nan")
            if objects and abs(a) < 0.06 and abs(b) < 0.06:
                depth -= 0.08
            points.append((a * depth, b * depth, depth))
    return points


def lzf_literal(data):
    """LZF 'compression' with literal runs only (a valid stream for any LZF decoder)."""
    out = bytearray()
    for i in range(0, len(data), 32):
        chunk = data[i:i + 32]
        out.append(len(chunk) - 1)
        out += chunk
    return bytes(out)


def pcd_compressed(points):
    # binary_compressed stores the fields one after the other (x x x ... y y y ... z z z ...).
    raw = b"".join(struct.pack("<%df" % len(points), *[p[k] for p in points]) for k in range(3))
    packed = lzf_literal(raw)
    return pcd_header(len(points), "binary_compressed") + struct.pack("<II", len(packed),
                                                                      len(raw)) + packed


def ply_header(encoding, n_vertices, n_faces, list_types="uchar int"):
    text = "ply\nformat %s 1.0\nelement vertex %d\nproperty float x\nproperty float y\n" \
           "property float z\n" % (encoding, n_vertices)
    if n_faces is not None:
        text += "element face %d\nproperty list %s vertex_indices\n" % (n_faces, list_types)
    return (text + "end_header\n").encode()


def ply_binary(vertices, triangles, declared_vertices=None):
    nv = len(vertices) if declared_vertices is None else declared_vertices
    body = b"".join(struct.pack("<3f", *v) for v in vertices)
    body += b"".join(struct.pack("<B3i", 3, *t) for t in triangles)
    return ply_header("binary_little_endian", nv, len(triangles) if triangles else None) + body


def ply_ascii(vertices, triangles):
    body = "".join("%r %r %r\n" % v for v in vertices)
    body += "".join("3 %d %d %d\n" % t for t in triangles)
    return ply_header("ascii", len(vertices), len(triangles) if triangles else None) + \
        body.encode()


def stl_binary(vertices, triangles, declared=None):
    n = len(triangles) if declared is None else declared
    out = bytearray(b"binary stl written by bad_inputs.py".ljust(80, b" "))
    out += struct.pack("<I", n)
    for t in triangles:
        out += struct.pack("<3f", 0.0, 0.0, 0.0)
        for i in t:
            out += struct.pack("<3f", *vertices[i])
        out += b"\0\0"
    return bytes(out)


def off_ascii(vertices, triangles, declared=None):
    nv = len(vertices) if declared is None else declared
    text = "OFF\n%d %d 0\n" % (nv, len(triangles))
    text += "".join("%r %r %r\n" % v for v in vertices)
    text += "".join("3 %d %d %d\n" % t for t in triangles)
    return text.encode()


def obj_text(vertices, triangles):
    text = "".join("v %r %r %r\n" % v for v in vertices)
    return (text + "".join("f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in triangles)).encode()


def cut(data, header_bytes):
    """data cut in the middle of what follows the header (not on a record boundary)."""
    return data[:header_bytes + (len(data) - header_bytes) // 2 + 3]


# --- the cases --------------------------------------------------------------------------------

def make_cases(tmp, build_dir):
    def write(name, data):
        path = os.path.join(tmp, name)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "wb") as f:
            f.write(data if isinstance(data, bytes) else data.encode())
        return path

    cases = []

    def add(group, label, path, extra=(), names=None, **kwargs):
        cases.append(Case(group, label, list(extra) + [path], names or [path], **kwargs))

    points = cylinder_points(2000)
    vertices, triangles = cylinder_mesh()
    valid_ply = write("valid/can.ply", ply_binary(vertices, triangles))
    add("control", "valid binary PLY mesh", valid_ply, expect_ok=True)
    add("control", "valid ascii PCD", write("valid/can.pcd", pcd_ascii(points)), expect_ok=True)
    add("control", "valid binary_compressed PCD", write("valid/can_c.pcd", pcd_compressed(points)),
        expect_ok=True)

    # Truncated: a valid binary file cut in the middle of its data.
    add("truncated", "binary PCD cut mid-data",
        write("truncated/binary.pcd", cut(pcd_binary(points), len(pcd_header(0, "binary")))))
    compressed = pcd_compressed(points)
    add("truncated", "binary_compressed PCD cut mid-data",
        write("truncated/compressed.pcd", compressed[:len(compressed) // 2]))
    add("truncated", "binary PLY cut mid-faces",
        write("truncated/binary.ply", cut(ply_binary(vertices, triangles), 12 * len(vertices))))
    add("truncated", "binary STL cut mid-triangle",
        write("truncated/binary.stl", cut(stl_binary(vertices, triangles), 84)))
    off = off_ascii(vertices, triangles)
    add("truncated", "ascii OFF cut mid-vertices", write("truncated/ascii.off", off[:200]))

    # Lying header: a declared count larger than the data.
    three = points[:3]
    add("lying header", "PCD POINTS 1000000000, 3 points (ascii)",
        write("lying/ascii.pcd", pcd_ascii(three, declared=1000000000)))
    add("lying header", "PCD POINTS 1000000000, 3 points (binary)",
        write("lying/binary.pcd", pcd_binary(three, declared=1000000000)))
    add("lying header", "PLY element vertex 1000, 3 vertices (binary)",
        write("lying/binary.ply", ply_binary(three, [], declared_vertices=1000)))
    add("lying header", "STL 1000 triangles declared, 2 present",
        write("lying/binary.stl", stl_binary(vertices, triangles[:2], declared=1000)))
    add("lying header", "OFF 1000 vertices declared, 3 present",
        write("lying/ascii.off", off_ascii(three, [(0, 1, 2)], declared=1000)))

    # Garbage: random bytes with a valid extension.
    rng = random.Random(8)
    for ext in ("pcd", "ply", "stl", "obj", "off"):
        add("garbage", "64 KiB of random bytes, ." + ext,
            write("garbage/random." + ext, bytes(rng.getrandbits(8) for _ in range(65536))))

    # Huge counts.
    add("huge counts", "PLY element vertex 4294967295 (binary)",
        write("huge/vertex_count.ply", ply_header("binary_little_endian", 4294967295, None) +
              struct.pack("<3f", 0, 0, 0)))
    add("huge counts", "PLY element vertex 4294967295 (ascii)",
        write("huge/vertex_count_ascii.ply", ply_header("ascii", 4294967295, None) + b"0 0 0\n"))
    list_face = ply_header("binary_little_endian", 3, 1, "uint int") + b"".join(
        struct.pack("<3f", *p) for p in three) + struct.pack("<I", 2 ** 31) + struct.pack(
            "<3i", 0, 1, 2)
    add("huge counts", "PLY face list count 2^31 (binary)", write("huge/list_count.ply", list_face))
    add("huge counts", "PLY face list count 2^31 (ascii)",
        write("huge/list_count_ascii.ply", ply_header("ascii", 3, 1) +
              "".join("%r %r %r\n" % p for p in three).encode() + b"2147483648 0 1 2\n"))
    add("huge counts", "STL 4294967295 triangles declared",
        write("huge/triangles.stl", stl_binary(vertices, triangles[:1], declared=4294967295)))
    add("huge counts", "PCD WIDTH/POINTS 18446744073709551615",
        write("huge/points.pcd", pcd_header(0, "binary", 18446744073709551615) +
              struct.pack("<3f", 0, 0, 0)))

    # NaN / Inf coordinates.
    nan, inf = float("nan"), float("inf")
    add("NaN/Inf", "all points NaN (ascii PCD)",
        write("nan/all_nan.pcd", pcd_ascii([(nan, nan, nan)] * 100)))
    add("NaN/Inf", "all points NaN (binary PLY mesh)",
        write("nan/all_nan.ply", ply_binary([(nan, 0.0, 0.0)] * len(vertices), triangles)))
    some_inf = list(points)
    for i in range(0, len(some_inf), 100):
        some_inf[i] = (inf, some_inf[i][1], -inf)
    add("NaN/Inf", "20 of 2000 points Inf (binary PCD)", write("nan/some_inf.pcd",
                                                             pcd_binary(some_inf)),
        expect_ok=True, warning="20 points with a NaN or infinite coordinate were dropped")

    # Empty files and files without geometry.
    for ext in ("pcd", "ply", "stl", "obj", "off"):
        add("empty", "0 bytes, ." + ext, write("empty/empty." + ext, b""))
    add("empty", "PCD with POINTS 0", write("empty/no_points.pcd", pcd_header(0, "ascii")))
    add("empty", "PLY with element vertex 0", write("empty/no_vertices.ply",
                                                     ply_header("ascii", 0, None)))

    # Degenerate geometry.
    add("degenerate", "1000 identical points", write("degenerate/identical.pcd",
                                                       pcd_ascii([(0.1, 0.2, 0.3)] * 1000)))
    add("degenerate", "3 collinear points", write("degenerate/collinear.pcd",
                                                    pcd_ascii([(0, 0, 0), (0, 0, 0.1),
                                                               (0, 0, 0.2)])))
    add("degenerate", "2 points", write("degenerate/two.pcd", pcd_ascii(points[:2])))
    # Without filters the outlier removal does not stop them first: what the later stages say.
    no_filters = write("config/no_filters.yaml", "signature: ours+profile\nmodel: %s\n"
                       % os.path.join(REPO, "models", "default"))
    for name, label in (("identical", "1000 identical points"), ("collinear", "3 collinear points"),
                        ("two", "2 points")):
        add("degenerate", label + ", no filters", os.path.join(tmp, "degenerate", name + ".pcd"),
            ["--config", no_filters])
    flat = [(0.0, 0.0, 0.0), (0.05, 0.0, 0.0), (0.1, 0.0, 0.0), (0.1, 0.0, 0.0)]
    add("degenerate", "mesh of zero-area triangles (PLY)",
        write("degenerate/zero_area.ply", ply_binary(flat, [(0, 1, 2), (1, 2, 3), (0, 0, 1)])))
    add("degenerate", "mesh of zero-area triangles (OBJ)",
        write("degenerate/zero_area.obj", obj_text(flat, [(0, 1, 2), (1, 2, 3)])))

    # The camera's pose: a VIEWPOINT that is garbage (the header's 9th line), a --sensor-origin
    # or --up that is not a direction, a camera inside the object.
    for label, viewpoint, name in (
            ("VIEWPOINT with 6 numbers", "0 0 0 1 0 0", "expected 'VIEWPOINT tx ty tz qw qx qy qz'"),
            ("VIEWPOINT with a NaN", "0.5 nan 0.3 1 0 0 0", "VIEWPOINT value 'nan'"),
            ("VIEWPOINT with a word", "0.5 0 0.3 one 0 0 0", "VIEWPOINT value 'one'"),
            ("VIEWPOINT quaternion of length 2", "0.5 0 0.3 2 0 0 0", "has length 2")):
        path = write("viewpoint/%s.pcd" % re.sub(r"\W+", "_", label),
                     pcd_ascii(points, viewpoint=viewpoint))
        add("camera pose", label, path, names=[path, "PCD header line 9", name])
    valid_pcd = os.path.join(tmp, "valid", "can.pcd")
    for option, value, name in (("--sensor-origin", "0.5,0", "expected 3 comma-separated numbers"),
                                ("--sensor-origin", "0.5,nan,0.3", "'nan' is not a finite number"),
                                ("--sensor-origin", "x,y,z", "'x' is not a finite number"),
                                ("--sensor-origin", "1e39,0,0", "beyond the range of a float"),
                                ("--up", "0,0,0", "has no length")):
        cases.append(Case("camera pose", "%s %s" % (option, value),
                          [option + "=" + value, valid_pcd], [option if option != "--up" else
                                                              "up direction", name]))
    cases.append(Case("camera pose", "--sensor-origin with --no-sensor-origin",
                      ["--sensor-origin=0.5,0,0.3", "--no-sensor-origin", valid_pcd],
                      ["exclude each other"]))
    add("camera pose", "camera inside the object (VIEWPOINT at the can's centre)",
        write("viewpoint/inside.pcd", pcd_ascii(points, viewpoint="0 0 0.1 1 0 0 0")),
        expect_ok=True, warning="the sensor origin lies inside the object's bounding box")

    # Corrupt model bundles: copies of models/default with one thing wrong.
    source = os.path.join(REPO, "models", "default")

    def bundle(name, change):
        folder = os.path.join(tmp, "bundle", name)
        shutil.copytree(source, folder)
        change(folder)
        return folder

    def edit(folder, file, function):
        path = os.path.join(folder, file)
        with open(path, "rb") as f:
            data = f.read()
        with open(path, "wb") as f:
            f.write(function(data))

    def bundle_case(label, name, file, change):
        folder = bundle(name, change)
        cases.append(Case("corrupt bundle", label, ["--model", folder, valid_ply],
                          [os.path.join(folder, file) if file else folder]))

    bundle_case("bottle.svm cut in half", "truncated_svm", "bottle.svm",
                lambda d: edit(d, "bottle.svm", lambda b: b[:len(b) // 2]))
    bundle_case("scaling.txt with one row missing", "short_scaling", "scaling.txt",
                lambda d: edit(d, "scaling.txt", lambda b: b"\n".join(b.split(b"\n")[:-2]) +
                               b"\n"))
    bundle_case("signature.txt of another signature (esf)", "other_signature", "signature.txt",
                lambda d: edit(d, "signature.txt", lambda b: b"configuration esf\nsize 640\n"))
    # The message names the bundle and both signatures, not the file.
    bundle_case("signature.txt of the same size, other settings (handle=hough)",
                "other_settings", None,
                lambda d: edit(d, "signature.txt",
                               lambda b: b.replace(b"handle=cylinder", b"handle=hough")))
    bundle_case("parameters.txt missing", "no_parameters", "parameters.txt",
                lambda d: os.remove(os.path.join(d, "parameters.txt")))

    def nan_in_sv(b):
        lines = b.split(b"\n")
        sv = lines.index(b"SV") + 1
        lines[sv] = re.sub(rb"3:[^ ]+", b"3:nan", lines[sv])
        return b"\n".join(lines)

    bundle_case("NaN in a support vector of mug.svm", "nan_sv", "mug.svm",
                lambda d: edit(d, "mug.svm", nan_in_sv))

    # Bad configurations (model: points to the shipped bundle).
    model_line = "model: %s\n" % source

    def config_case(label, name, text, key):
        path = write("config/" + name, text)
        cases.append(Case("bad config", label, ["--config", path, valid_ply], [path] + key))

    config_case("YAML syntax error", "syntax.yaml", "signature: ours\nfilters: [\n" + model_line,
                ["line "])
    config_case("unknown key", "unknown_key.yaml", "signatur: ours\n" + model_line,
                ["'signatur'"])
    config_case("negative leaf size", "negative_leaf.yaml",
                "filters:\n  - type: voxel_grid\n    leaf_size_m: -0.003\n" + model_line,
                ["leaf_size_m"])
    config_case("unknown grasp strategy", "unknown_strategy.yaml",
                "grasp:\n  strategies:\n    mug: [pinch]\n" + model_line, ["'pinch'"])
    # yaml-cpp 0.7 stops at 500 levels (DeepRecursion); below that the nesting reaches our code.
    for depth in (400, 10000):
        config_case("flow sequence nested %d deep" % depth, "deep%d.yaml" % depth,
                    "signature: ours\n" + model_line + "filters: " + "[" * depth + "]" * depth +
                    "\n", ["filters" if depth < 499 else "nested too deeply"])
    big = "signature: ours\n" + model_line + "grasp:\n  strategies:\n    mug: ["
    item = "bottle_side, "
    big += item * ((10 * 2 ** 20 - len(big)) // len(item)) + "bottle_side]\n"
    config_case("10 MiB configuration file", "big.yaml", big, [])

    # Whole frames (--scene): no table or no object is a result with a warning, not an error.
    nan = float("nan")
    add("scene", "640 x 480 frame of only NaN", write("scene/nan.pcd",
        pcd_organized(640, 480, [(nan, nan, nan)] * (640 * 480))), ["--scene"],
        expect_ok=True, warning="no table: the frame has no finite point")
    rng = random.Random(5)
    blob = [(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(0.5, 1.5))
            for _ in range(160 * 120)]
    add("scene", "frame without a plane (random points)",
        write("scene/no_plane.pcd", pcd_organized(160, 120, blob)), ["--scene"],
        expect_ok=True, warning="no table: ")
    add("scene", "table without any object", write("scene/empty_table.pcd",
        pcd_organized(160, 120, kinect_table())), ["--scene"], expect_ok=True,
        warning="no object on the table")
    # A plane through the camera: one image row sees all of it, edge-on.
    edge = [(nan, nan, nan)] * (160 * 120)
    for u in range(160):
        for depth in (0.8,):
            edge[60 * 160 + u] = ((u - 80) / 262.4 * depth, 0.0, depth)
    add("scene", "a plane seen edge-on (one image row)",
        write("scene/edge_on.pcd", pcd_organized(160, 120, edge)), ["--scene"], expect_ok=True,
        warning="no table: ")
    wall = [((u - 80) / 262.4, (v - 60) / 262.4, 1.0) for v in range(120) for u in range(160)]
    add("scene", "a wall facing the camera, no table", write("scene/wall.pcd",
        pcd_organized(160, 120, wall)), ["--scene"], expect_ok=True,
        warning="none within 45 deg of the expected up")
    table = kinect_table(objects=True)
    frame = pcd_organized(160, 120, table)
    add("scene", "truncated frame", write("scene/truncated.pcd", frame[:len(frame) // 2]),
        ["--scene"], ["declares"])
    add("scene", "a mesh given as a frame", valid_ply, ["--scene"], [valid_ply, "faces"])
    # 10 million points, unorganized: over scene max_unorganized_points, refused before any work.
    big = os.path.join(tmp, "scene", "ten_million.pcd")
    n = 10000000
    with open(big, "wb") as f:
        f.write(pcd_header(n, "binary"))
        pattern = array.array("f", [v for i in range(1000) for v in (0.001 * i, 0.0, 1.0)])
        block = pattern.tobytes() * 100
        for _ in range(n // 100000):
            f.write(block)
    add("scene", "10 million points, unorganized", big, ["--scene"],
        [big, "max_unorganized_points"])

    # Not a file.
    missing = os.path.join(tmp, "missing", "mug.ply")
    add("not a file", "missing file", missing)
    folder = os.path.join(tmp, "folder.ply")
    os.makedirs(folder)
    add("not a file", "a folder named like an object file", folder)
    add("not a file", "missing configuration", valid_ply,
        ["--config", os.path.join(tmp, "missing.yaml")], [os.path.join(tmp, "missing.yaml")])
    add("not a file", "missing model folder", valid_ply,
        ["--model", os.path.join(tmp, "no_bundle")], [os.path.join(tmp, "no_bundle")])
    return cases


# --- running and checking ---------------------------------------------------------------------

def run_case(case, app):
    start = time.monotonic()
    try:
        process = subprocess.run([app, "-q"] + case.args, stdout=subprocess.PIPE,
                                 stderr=subprocess.PIPE, timeout=KILL_AFTER_S)
        case.status = process.returncode
        case.stdout = process.stdout.decode("utf-8", "replace")
        case.stderr = process.stderr.decode("utf-8", "replace")
    except subprocess.TimeoutExpired as e:
        case.status = None
        case.stderr = (e.stderr or b"").decode("utf-8", "replace")
        case.problems.append("killed after %.0f s" % KILL_AFTER_S)
    case.seconds = time.monotonic() - start


def error_lines(case):
    return [line for line in case.stderr.splitlines()
            if line.strip() and not TOTALS_LINE.match(line)]


def check_case(case):
    problems = case.problems
    for pattern in CRASH_PATTERNS:
        if pattern in case.stderr:
            problems.append("stderr has %r" % pattern)
    if case.status is not None and case.status < 0:
        problems.append("killed by signal %d" % -case.status)
    lines = error_lines(case)
    if case.expect_ok:
        if case.status != 0:
            problems.append("exit code %s, expected 0" % case.status)
        if lines:
            problems.append("stderr has %d line(s), expected none" % len(lines))
        if case.warning and case.warning not in case.stdout:
            problems.append("no warning %r in the output" % case.warning)
        return
    if case.status != 1:
        problems.append("exit code %s, expected 1" % case.status)
    if len(lines) != 1:
        problems.append("%d lines on stderr, expected 1" % len(lines))
    elif not lines[0].startswith(APP + ": error: "):
        problems.append("stderr line does not start with '%s: error: '" % APP)
    else:
        for name in case.names:
            if name not in lines[0]:
                problems.append("the error does not name %r" % name)


def message(case, tmp):
    """The error line without the app prefix and with paths relative to the temporary folder."""
    lines = error_lines(case)
    if case.expect_ok:
        text = "(accepted, exit 0; warning: %s)" % (case.warning or "")
    elif not lines:
        text = "(nothing on stderr, exit %s)" % case.status
    else:
        text = lines[0]
        if text.startswith(APP + ": error: "):
            text = text[len(APP + ": error: "):]
        if len(lines) > 1:
            text += " (+%d more lines)" % (len(lines) - 1)
    text = text.replace(tmp + os.sep, "").replace(tmp, ".")
    text = text.replace(os.path.join(REPO, "models", "default"), "models/default")
    if len(text) > 200:
        text = text[:197] + "..."
    return text.replace("|", "\\|")


def markdown_table(cases, tmp):
    rows = ["| class | input | error message (after `pcl_grasp_classify: error: `) |",
            "| --- | --- | --- |"]
    for case in cases:
        if case.group == "control":
            continue
        rows.append("| %s | %s | `%s` |" % (case.group, case.label, message(case, tmp)))
    return "\n".join(rows) + "\n"


def update_markdown(path, table):
    with open(path) as f:
        text = f.read()
    begin, end = text.find(BEGIN_MARKER), text.find(END_MARKER)
    if begin < 0 or end < begin:
        sys.exit("bad_inputs.py: %s: no '%s' ... '%s' markers" % (path, BEGIN_MARKER, END_MARKER))
    text = text[:begin + len(BEGIN_MARKER)] + "\n" + table + text[end:]
    with open(path, "w") as f:
        f.write(text)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--build-dir", default="build", help="the build folder (bin/%s)" % APP)
    parser.add_argument("--markdown", metavar="FILE", help="write the table into FILE")
    parser.add_argument("--check", action="store_true", help="only check (the default)")
    parser.add_argument("--verbose", "-v", action="store_true", help="one line per case")
    parser.add_argument("--keep", metavar="DIR",
                        help="write the inputs into DIR (kept) instead of a temporary folder")
    args = parser.parse_args()
    app = os.path.join(os.path.abspath(args.build_dir), "bin", APP)
    if not os.access(app, os.X_OK):
        sys.exit("bad_inputs.py: %s: not found (build it, or give --build-dir)" % app)
    if args.check and args.markdown:
        parser.error("--check and --markdown are exclusive")

    if args.keep:
        tmp = os.path.abspath(args.keep)
        if os.path.exists(tmp) and os.listdir(tmp):
            sys.exit("bad_inputs.py: --keep %s: the folder is not empty" % tmp)
        os.makedirs(tmp, exist_ok=True)
    else:
        tmp = tempfile.mkdtemp(prefix="pcl_grasp_bad_inputs_")
    try:
        cases = make_cases(tmp, args.build_dir)
        for case in cases:
            run_case(case, app)
            check_case(case)
            if args.verbose:
                print("%-5s %5.2f s  exit %-4s %-16s %-45s %s" % (
                    "ok" if not case.problems else "FAIL", case.seconds, case.status,
                    case.group, case.label, message(case, tmp)))
        if args.markdown:
            update_markdown(args.markdown, markdown_table(cases, tmp))
        failed = [c for c in cases if c.problems]
        for case in failed:
            print("FAIL %s / %s: %s" % (case.group, case.label, "; ".join(case.problems)))
            print("     %s %s" % (APP, " ".join(case.args)))
            for line in case.stderr.splitlines()[:5]:
                print("     stderr: %s" % line[:300])
        print("bad_inputs.py: %d cases, %d failed, slowest %.2f s" % (
            len(cases), len(failed), max(c.seconds for c in cases)))
        return 1 if failed else 0
    finally:
        if not args.keep:
            shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
