"""Fixtures of the pcl_grasp Python tests (run by CTest as python.<file>; see CMakeLists.txt).

Every object is made by the project's own apps in a temporary folder (pcl_grasp_generate,
pcl_grasp_scan); results are compared with pcl_grasp_classify's JSON lines on the same files.
"""

import json
import os
import pathlib
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import pcl_grasp

BIN_DIR = pathlib.Path(os.environ.get("PCL_GRASP_BIN_DIR", "build/bin"))


# What test/python/CMakeLists.txt appends to ASAN_OPTIONS for the Python processes alone.
PYTHON_ONLY_ASAN_OPTIONS = ":detect_leaks=0"


def app_environment():
    """The environment for the project's apps: in a sanitizer build, without the ASan runtime
    preloaded into Python (the apps link their own; two would clash) and with the leak check that
    is off for Python alone."""
    env = dict(os.environ)
    env.pop("LD_PRELOAD", None)
    if env.get("ASAN_OPTIONS", "").endswith(PYTHON_ONLY_ASAN_OPTIONS):
        env["ASAN_OPTIONS"] = env["ASAN_OPTIONS"][:-len(PYTHON_ONLY_ASAN_OPTIONS)]
    return env


def run_app(name, *arguments, check=True):
    """Runs build/bin/<name> with the arguments; returns the CompletedProcess (text)."""
    command = [str(BIN_DIR / name)] + [str(a) for a in arguments]
    done = subprocess.run(command, capture_output=True, text=True, env=app_environment(),
                          timeout=600)
    if check and done.returncode != 0:
        raise AssertionError(f"{command} failed ({done.returncode}):\n{done.stderr}")
    return done


def classify_app(*arguments):
    """pcl_grasp_classify's JSON lines for the arguments, parsed."""
    out = run_app("pcl_grasp_classify", "--quiet", *arguments).stdout
    return [json.loads(line) for line in out.splitlines() if line.strip()]


def comparable(result_dict):
    """A classify JSON object without what two runs of the same input do not share: "file", and
    the timings' values (their keys, in order, stay)."""
    out = dict(result_dict)
    out.pop("file", None)
    out["timings_ms"] = list(out["timings_ms"].keys())
    return out


def write_ascii_pcd(path, points, viewpoint=None):
    """An ASCII PCD of float32 x y z (NaN rows written as nan), with VIEWPOINT tx ty tz 1 0 0 0
    when viewpoint is given. Values are printed with 9 significant digits: float32 exactly."""
    points = np.asarray(points, dtype=np.float32)
    vp = "0 0 0" if viewpoint is None else " ".join(repr(float(v)) for v in viewpoint)
    header = (f"# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
              f"WIDTH {len(points)}\nHEIGHT 1\nVIEWPOINT {vp} 1 0 0 0\nPOINTS {len(points)}\n"
              f"DATA ascii\n")
    rows = "\n".join(" ".join(f"{v:.9g}" for v in row) for row in points)
    pathlib.Path(path).write_text(header + rows + "\n")


def released_while(call, attempts=50):
    """Whether another thread ran Python code while call() was in the library. Thread switches
    are switched off (a switch interval of an hour), so that the other thread can only run when
    this one gives the GIL up; it gives it back at once (time.sleep(0)) so that this one never
    waits. Nothing is timed: the counter either moves during a call or it does not."""
    counter = [0]
    stop = threading.Event()

    def count():
        while not stop.is_set():
            counter[0] += 1
            time.sleep(0)

    previous = sys.getswitchinterval()
    sys.setswitchinterval(3600)
    thread = threading.Thread(target=count)
    thread.start()
    try:
        while counter[0] == 0:
            time.sleep(0.001)
        for _ in range(attempts):
            before = counter[0]
            call()
            if counter[0] != before:
                return True
        return False
    finally:
        stop.set()
        sys.setswitchinterval(previous)
        thread.join()


@pytest.fixture(scope="session")
def objects(tmp_path_factory):
    """Generated meshes: {kind: path} for mug, bottle, plate (pcl_grasp_generate)."""
    folder = tmp_path_factory.mktemp("objects")
    paths = {}
    for kind in ("mug", "bottle", "plate"):
        paths[kind] = folder / f"{kind}.ply"
        run_app("pcl_grasp_generate", kind, "-o", paths[kind])
    return paths


@pytest.fixture(scope="session")
def pipeline():
    """The shipped configuration."""
    return pcl_grasp.Pipeline()


@pytest.fixture(scope="session")
def mug_points(objects):
    """The generated mug as pcl_grasp_classify samples it (5000 points, seed 0)."""
    return pcl_grasp.load(objects["mug"])
