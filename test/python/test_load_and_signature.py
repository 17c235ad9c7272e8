"""pcl_grasp.load reads what the apps read; pcl_grasp.signature computes what pcl_grasp_features
computes."""

import csv
import io

import numpy as np
import pytest

import pcl_grasp
from conftest import run_app, write_ascii_pcd


def test_a_mesh_is_sampled_as_the_apps_sample_it(objects):
    points = pcl_grasp.load(objects["mug"])
    assert points.shape == (5000, 3) and points.dtype == np.float32
    assert not points.flags["C_CONTIGUOUS"] and points.strides == (16, 4)  # a view, no copy
    np.testing.assert_array_equal(points, pcl_grasp.load(objects["mug"], seed=0))
    assert not np.array_equal(points, pcl_grasp.load(objects["mug"], seed=1))
    assert pcl_grasp.load(objects["mug"], points=1234).shape == (1234, 3)
    assert abs(points[:, 2].min()) < 1e-3  # standing on z = 0


def test_units_and_up_axis(objects, tmp_path):
    upright = np.asarray(pcl_grasp.load(objects["bottle"]), dtype=np.float64)
    lying_mm = np.stack([upright[:, 0], upright[:, 2], -upright[:, 1]], axis=1) * 1000.0
    path = tmp_path / "lying_mm.pcd"
    write_ascii_pcd(path, lying_mm)
    back = pcl_grasp.load(path, units="mm", up="+Y")
    np.testing.assert_allclose(back, upright, atol=1e-6)
    np.testing.assert_allclose(pcl_grasp.load(path, units=0.001, up="+Y"), back)


def test_the_viewpoint_of_a_pcd(tmp_path, mug_points):
    path = tmp_path / "view.pcd"
    write_ascii_pcd(path, mug_points[:100], viewpoint=(0.5, -0.25, 0.75))
    points, origin = pcl_grasp.load(path, return_sensor_origin=True)
    np.testing.assert_array_equal(points, mug_points[:100])
    np.testing.assert_allclose(origin, [0.5, -0.25, 0.75])
    points, origin = pcl_grasp.load(path, units="cm", return_sensor_origin=True)
    np.testing.assert_allclose(origin, [0.005, -0.0025, 0.0075], rtol=1e-6)
    write_ascii_pcd(path, mug_points[:100])
    assert pcl_grasp.load(path, return_sensor_origin=True)[1] is None


@pytest.mark.parametrize("name", ["ours", "esf"])
def test_signature_is_pcl_grasp_features(objects, name):
    out = run_app("pcl_grasp_features", "--signature", name, objects["bottle"]).stdout
    header, row = list(csv.reader(io.StringIO(out)))
    assert header[1:-1] == pcl_grasp.signature_entry_names(name)
    theirs = np.array([float(v) for v in row[1:-1]])
    mine = pcl_grasp.signature(pcl_grasp.load(objects["bottle"]), name)
    assert mine.dtype == np.float32 and mine.shape == theirs.shape
    if name == "ours":
        np.testing.assert_allclose(mine, theirs, rtol=1e-5, atol=1e-7)
    else:  # PCL's ESF draws random point triples (seeded from the clock inside compute())
        assert np.isfinite(mine).all() and abs(mine.sum() - theirs.sum()) < 0.05 * theirs.sum()


def test_signature_up_and_names(objects):
    upright = np.asarray(pcl_grasp.load(objects["mug"]), dtype=np.float64)
    lying = np.stack([upright[:, 0], upright[:, 2], -upright[:, 1]], axis=1)
    np.testing.assert_allclose(pcl_grasp.signature(lying, up="+Y"), pcl_grasp.signature(upright),
                               rtol=1e-3, atol=1e-4)
    assert {"ours", "esf", "vfh"} <= set(pcl_grasp.signature_names())
    assert len(pcl_grasp.signature_entry_names("ours+esf")) == len(
        pcl_grasp.signature_entry_names()) + len(pcl_grasp.signature_entry_names("esf"))
