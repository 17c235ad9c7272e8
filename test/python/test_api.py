"""The module in Python's terms: docstrings and help(), keyword arguments, the gripper."""

import pydoc

import numpy as np
import pytest

import pcl_grasp


def test_help_documents_every_public_name():
    for name in pcl_grasp.__all__:
        if name == "__version__":
            continue
        value = getattr(pcl_grasp, name)
        assert value.__doc__, name
    text = pydoc.render_doc(pcl_grasp.Pipeline, renderer=pydoc.plaintext)
    assert "classify(" in text and "sensor_origin" in text and "GIL" in text
    assert "pcl_grasp.Pipeline" in repr(pcl_grasp.Pipeline)
    assert pcl_grasp.__version__.count(".") == 2


def test_pipeline_properties(pipeline):
    assert pipeline.classes == ["bottle", "plate", "mug"] or set(pipeline.classes) == {
        "bottle", "plate", "mug"}
    assert pipeline.config_path == pcl_grasp.default_config_path()
    assert pipeline.signature == "ours+profile"
    np.testing.assert_array_equal(pipeline.up, [0, 0, 1])
    assert pipeline.gripper == pcl_grasp.GripperModel()
    assert "Pipeline(config=" in repr(pipeline)


def test_gripper_defaults_and_replacement(objects):
    g = pcl_grasp.GripperModel()
    assert (g.max_opening, g.finger_depth, g.finger_width, g.palm_width, g.palm_depth) == \
        pytest.approx((0.085, 0.04, 0.02, 0.12, 0.06))
    wide = pcl_grasp.GripperModel(max_opening=0.14, palm_width=0.16)
    assert pcl_grasp.Pipeline(gripper=wide).gripper == wide
    assert "max_opening=0.14" in repr(wide)
    with pytest.raises(TypeError):
        pcl_grasp.GripperModel(0.1)  # keyword-only


def test_a_gripper_that_cannot_open_wide_enough(objects):
    narrow = pcl_grasp.GripperModel(max_opening=0.01, palm_width=0.12)
    points = pcl_grasp.load(objects["bottle"])
    result = pcl_grasp.Pipeline(gripper=narrow).classify(points)
    assert result.label == "bottle"
    assert result.grasp is None or not result.grasp.feasible
    assert result.warnings
    normal = pcl_grasp.Pipeline().classify(points)
    assert normal.grasp.feasible


def test_result_repr_and_json(pipeline, mug_points):
    result = pipeline.classify(mug_points)
    assert repr(result).startswith("Result(label='mug'")
    assert repr(result.grasp).startswith("Grasp(strategy=")
    assert result.to_json().startswith('{"class":"mug"')
    assert np.isclose(np.linalg.norm(result.grasp.approach), 1.0)
