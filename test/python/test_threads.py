"""Threads with a Pipeline each classify at the same time and get the results a single thread
gets; threads sharing one Pipeline take turns; the GIL is released while the library runs (another
thread runs Python code meanwhile)."""

import subprocess
import sys
import threading

import pcl_grasp
from conftest import comparable, released_while

ROUNDS = 6


def classify_rounds(pipeline, points, barrier, out):
    barrier.wait()
    out.extend(comparable(pipeline.classify(points).to_dict()) for _ in range(ROUNDS))


def run_threads(pipelines, inputs):
    barrier = threading.Barrier(len(inputs))
    outputs = [[] for _ in inputs]
    errors = []

    def target(i):
        try:
            classify_rounds(pipelines[i], inputs[i], barrier, outputs[i])
        except BaseException as e:  # reported below, not lost in the thread
            errors.append(e)
            barrier.abort()

    threads = [threading.Thread(target=target, args=(i,)) for i in range(len(inputs))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors, errors
    return outputs


def test_two_threads_with_a_pipeline_each(objects):
    inputs = [pcl_grasp.load(objects["mug"]), pcl_grasp.load(objects["bottle"])]
    serial = pcl_grasp.Pipeline()
    expected = [comparable(serial.classify(points).to_dict()) for points in inputs]
    assert [e["class"] for e in expected] == ["mug", "bottle"]
    outputs = run_threads([pcl_grasp.Pipeline(), pcl_grasp.Pipeline()], inputs)
    for want, got in zip(expected, outputs):
        assert got == [want] * ROUNDS


def test_two_threads_sharing_one_pipeline_take_turns(objects):
    inputs = [pcl_grasp.load(objects["plate"]), pcl_grasp.load(objects["mug"])]
    shared = pcl_grasp.Pipeline()
    expected = [comparable(shared.classify(points).to_dict()) for points in inputs]
    outputs = run_threads([shared, shared], inputs)
    for want, got in zip(expected, outputs):
        assert got == [want] * ROUNDS


FRESH_INTERPRETER = r"""
import sys, threading
import numpy as np
import pcl_grasp

points = {kind: pcl_grasp.load(path) for kind, path in zip(sys.argv[1::2], sys.argv[2::2])}
barrier = threading.Barrier(len(points))
labels = {}

def target(kind):
    barrier.wait()
    pipeline = pcl_grasp.Pipeline()          # built at the same time as the others
    labels[kind] = pipeline.classify(points[kind]).label   # first calls at the same time

threads = [threading.Thread(target=target, args=(kind,)) for kind in points]
for t in threads:
    t.start()
for t in threads:
    t.join()
print(" ".join(f"{kind}={labels.get(kind)}" for kind in points))
"""


def test_pipelines_built_and_first_used_in_threads_at_once(objects):
    # In a fresh interpreter, so that nothing was initialised by an earlier call; the timeout
    # only stops a deadlock from hanging the suite.
    arguments = [str(a) for kind in ("mug", "bottle", "plate") for a in (kind, objects[kind])]
    done = subprocess.run([sys.executable, "-c", FRESH_INTERPRETER] + arguments,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == ["mug=mug", "bottle=bottle", "plate=plate"]


def test_the_gil_is_released_while_the_library_runs(objects, pipeline):
    points = pcl_grasp.load(objects["mug"], points=20000)
    assert released_while(lambda: pipeline.classify(points))
    assert released_while(lambda: pipeline.classify_file(objects["mug"]))
    assert released_while(lambda: pcl_grasp.load(objects["mug"], points=20000))
    assert released_while(lambda: pcl_grasp.signature(points))


def test_a_call_that_keeps_the_gil_is_caught():
    # The check itself: pure Python work, which never gives the GIL up, does not let the other
    # thread run.
    assert not released_while(lambda: sorted(range(200000), key=lambda v: -v), attempts=5)
