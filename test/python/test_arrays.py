"""Every accepted array layout gives the same result as the plain float32 C-order array."""

import numpy as np
import pytest

import pcl_grasp
from conftest import comparable


def layouts(points32):
    """(name, array) for each accepted dtype and memory layout, all holding the same values."""
    p64 = points32.astype(np.float64)
    padded = np.concatenate([points32, np.ones((len(points32), 1), np.float32)], axis=1)
    raw = np.zeros(len(points32) * 24 + 1, np.uint8)
    unaligned = np.frombuffer(raw.data, dtype=np.float64, count=len(points32) * 3,
                              offset=1).reshape(-1, 3)
    unaligned[...] = p64
    return [
        ("float32 C", np.ascontiguousarray(points32)),
        ("float32 Fortran", np.asfortranarray(points32)),
        ("float64 C", np.ascontiguousarray(p64)),
        ("float64 Fortran", np.asfortranarray(p64)),
        ("float32 columns of an (N, 4) array", padded[:, :3]),
        ("float64 every row twice, strided", np.repeat(p64, 2, axis=0)[::2]),
        ("float64 unaligned", unaligned),
        ("float32 view of load()", points32),
        ("list of lists", p64.tolist()),
        ("tuple of tuples", tuple(map(tuple, p64.tolist()))),
    ]


def test_every_layout_gives_the_same_result(pipeline, mug_points):
    assert mug_points.dtype == np.float32 and mug_points.strides == (16, 4)  # load()'s view
    expected = comparable(pipeline.classify(np.ascontiguousarray(mug_points)).to_dict())
    for name, array in layouts(mug_points):
        assert comparable(pipeline.classify(array).to_dict()) == expected, name


def test_float64_values_are_rounded_to_float32(pipeline, mug_points):
    # The pipeline works in float32 (PCL's PointXYZ): float64 input is rounded to nearest.
    p64 = mug_points.astype(np.float64) + 1e-12
    assert comparable(pipeline.classify(p64).to_dict()) == comparable(
        pipeline.classify(mug_points).to_dict())


def test_the_input_array_is_not_modified(pipeline, mug_points):
    points = np.array(mug_points, dtype=np.float64, order="F")
    points[3] = np.nan
    before = points.copy()
    pipeline.classify(points)
    np.testing.assert_array_equal(points, before)


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_rows_with_a_non_finite_coordinate_are_dropped(pipeline, mug_points, bad):
    points = np.array(mug_points, dtype=np.float64)
    spoiled = np.insert(points, [0, 100, 100, len(points)], [bad, 0.0, 0.0], axis=0)
    spoiled[101] = [0.0, 0.0, bad]
    result = pipeline.classify(spoiled)
    clean = pipeline.classify(points)
    assert result.input_points == clean.input_points == len(points)
    assert result.warnings == ["4 points with a NaN or infinite coordinate were dropped"] + \
        clean.warnings
    without_warning = comparable(result.to_dict())
    without_warning["warnings"] = without_warning["warnings"][1:]
    assert without_warning == comparable(clean.to_dict())


def test_an_array_that_pcl_grasp_returned_is_accepted_back(pipeline, mug_points):
    result = pipeline.classify(mug_points)
    again = pipeline.classify(result.aligned_points)  # read-only, in the aligned frame
    assert again.label == result.label
    with pytest.raises(ValueError):
        result.aligned_points[0, 0] = 1.0
