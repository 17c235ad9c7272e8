"""Every bad input is a Python exception with the library's message, never a crash."""

import errno
import pathlib

import numpy as np
import pytest

import pcl_grasp


def test_the_exception_family():
    for name in ("InputError", "ParameterError", "ModelError", "ConfigError"):
        assert issubclass(getattr(pcl_grasp, name), pcl_grasp.Error)
    assert issubclass(pcl_grasp.Error, RuntimeError)
    assert issubclass(pcl_grasp.InputError, ValueError)
    assert issubclass(pcl_grasp.ParameterError, ValueError)
    assert not issubclass(pcl_grasp.ModelError, ValueError)
    assert not issubclass(pcl_grasp.ConfigError, ValueError)
    assert pcl_grasp.ConfigError.__module__ == "pcl_grasp"


@pytest.mark.parametrize("points, message", [
    (np.zeros((10,)), r"expected an \(N, 3\) array of x, y, z, got shape \(10,\)"),
    (np.zeros((10, 2)), r"got shape \(10, 2\)"),
    (np.zeros((10, 4)), r"got shape \(10, 4\)"),
    (np.zeros((10, 3, 1)), r"got shape \(10, 3, 1\)"),
    (np.zeros((3, 10)), r"got shape \(3, 10\)"),
    (np.float64(1.0), r"got shape \(\)"),
    (np.zeros((0, 3)), r"the array is empty \(0 points\)"),
    (np.zeros((10, 3), np.int64), r"expected float32 or float64 values, got int64"),
    (np.zeros((10, 3), np.float16), r"got float16"),
    (np.zeros((10, 3), np.complex128), r"got complex128"),
    (np.zeros((10, 3), bool), r"got bool"),
    (np.zeros((10, 3), object), r"got object"),
    (np.zeros((10, 3), ">f8"), r"non-native byte order"),
    (np.full((10, 3), np.nan), r"all 10 rows have a NaN or infinite coordinate"),
    (np.full((4, 3), np.inf), r"all 4 rows have a NaN or infinite coordinate"),
    ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], r"got int64"),
    ("mug.ply", r"got <U7"),
    (None, r"got object"),
])
def test_bad_arrays_are_value_errors(pipeline, points, message):
    with pytest.raises(ValueError, match="^points: .*" + message) as caught:
        pipeline.classify(points)
    assert isinstance(caught.value, pcl_grasp.InputError)
    with pytest.raises(ValueError, match="^points: .*" + message):
        pcl_grasp.signature(points)


def test_a_ragged_list_is_numpys_value_error(pipeline):
    with pytest.raises(ValueError):
        pipeline.classify([[0.0, 0.0, 0.0], [1.0, 2.0]])


def test_coordinates_beyond_the_pipelines_range_name_the_row(pipeline, mug_points):
    points = np.array(mug_points, dtype=np.float64)
    points[7] = [1e300, 0.0, 0.0]  # finite in float64, infinite in float32: not dropped silently
    with pytest.raises(pcl_grasp.InputError, match=r"^points: row 7 lies beyond 100000 m"):
        pipeline.classify(points)
    points[7] = [0.0, -2e5, 0.0]
    with pytest.raises(pcl_grasp.InputError, match=r"^points: row 7 lies beyond"):
        pipeline.classify(points.astype(np.float32))


@pytest.mark.parametrize("points, message", [
    (np.eye(3)[:2] * 0.05,
     r"voxel_neighbour_outlier_removal: needs at least min_block_points = 5 points .* got 2"),
    (np.zeros((50, 3)), r"voxel_neighbour_outlier_removal: .* got 1"),  # one point, 50 times
    # A line of cells has at most 3 points in a block: the outlier stage leaves nothing.
    (np.stack([np.linspace(0, 0.1, 50)] + [np.zeros(50)] * 2, 1),
     r"no points left after filter stage 'voxel_neighbour_outlier_removal'"),
])
def test_tiny_and_degenerate_clouds_are_input_errors(pipeline, points, message):
    with pytest.raises(pcl_grasp.InputError, match=message):
        pipeline.classify(points)


@pytest.mark.parametrize("origin, error, message", [
    ((1.0, 2.0), pcl_grasp.ParameterError, r"^sensor_origin: expected three numbers"),
    ([[1.0, 2.0, 3.0]], pcl_grasp.ParameterError, r"^sensor_origin: expected three numbers"),
    ("1,2,3", pcl_grasp.ParameterError, r"got a string"),
    ((1.0, "x", 3.0), pcl_grasp.ParameterError, r"^sensor_origin: expected three numbers"),
    ((np.nan, 0.0, 1.0), pcl_grasp.InputError, r"the sensor origin is not finite"),
    ((1e6, 0.0, 1.0), pcl_grasp.InputError, r"the sensor origin lies beyond"),
])
def test_bad_sensor_origins(pipeline, mug_points, origin, error, message):
    with pytest.raises(error, match=message):
        pipeline.classify(mug_points, sensor_origin=origin)


@pytest.mark.parametrize("up, message", [
    ((0.0, 0.0, 0.0), r"up"),
    ((np.nan, 0.0, 1.0), r"up"),
    ("sideways", r"^up: "),
    ((0.0, 1.0), r"^up: expected"),
])
def test_bad_up_directions(pipeline, mug_points, up, message):
    with pytest.raises(pcl_grasp.ParameterError, match=message):
        pipeline.classify(mug_points, up=up)


def test_a_sensor_origin_inside_the_object_is_a_warning(pipeline, mug_points):
    result = pipeline.classify(mug_points, sensor_origin=np.mean(mug_points, axis=0))
    assert result.sensor_origin is None
    assert any("inside the object's bounding box" in w for w in result.warnings)


def test_missing_files_are_file_not_found_errors(tmp_path, objects):
    missing = tmp_path / "no_such.ply"
    with pytest.raises(FileNotFoundError) as caught:
        pcl_grasp.load(missing)
    assert caught.value.errno == errno.ENOENT and caught.value.filename == str(missing)
    with pytest.raises(FileNotFoundError):
        pcl_grasp.load(str(missing))
    with pytest.raises(FileNotFoundError) as caught:
        pcl_grasp.Pipeline(config=tmp_path / "no_such.yaml")
    assert caught.value.filename == str(tmp_path / "no_such.yaml")
    with pytest.raises(FileNotFoundError):
        pcl_grasp.Pipeline(model=tmp_path / "no_such_bundle")
    with pytest.raises(FileNotFoundError):
        pcl_grasp.Pipeline().classify_file(missing)


def test_malformed_files_are_input_errors(tmp_path):
    path = tmp_path / "broken.ply"
    path.write_bytes(b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n1\n")
    with pytest.raises(pcl_grasp.InputError, match=str(path)):
        pcl_grasp.load(path)
    path = tmp_path / "unknown.xyz"
    path.write_text("0 0 0\n")
    with pytest.raises(pcl_grasp.InputError):
        pcl_grasp.load(path)
    with pytest.raises(pcl_grasp.InputError):
        pcl_grasp.load(tmp_path)  # a folder


@pytest.mark.parametrize("options, message", [
    (dict(units="furlong"), "furlong"),
    (dict(units=-1.0), "scale"),
    (dict(up="+W"), "W"),
    (dict(points=0), r"points must be in \[1, "),
    (dict(points=-5), r"points must be in \[1, "),
    (dict(seed=-1), "seed"),
])
def test_bad_load_options_are_parameter_errors(objects, options, message):
    with pytest.raises(pcl_grasp.ParameterError, match=message):
        pcl_grasp.load(objects["mug"], **options)


def test_bad_classify_file_options(objects, pipeline):
    with pytest.raises(pcl_grasp.ParameterError, match="exclude each other"):
        pipeline.classify_file(objects["mug"], sensor_origin=(1, 0, 0),
                               ignore_file_sensor_origin=True)
    with pytest.raises(pcl_grasp.ParameterError, match=r"points must be in \[1, "):
        pipeline.classify_file(objects["mug"], points=0)
    with pytest.raises(pcl_grasp.ParameterError, match="furlong"):
        pipeline.classify_file(objects["mug"], units="furlong")


def test_bad_configurations_are_config_errors(tmp_path):
    config = tmp_path / "pipeline.yaml"
    config.write_text("filters:\n  - type: voxel_gird\n")
    with pytest.raises(pcl_grasp.ConfigError, match=r"unknown filter stage 'voxel_gird'"):
        pcl_grasp.Pipeline(config=config)
    config.write_text("signatur: ours\n")
    with pytest.raises(RuntimeError, match=r"unknown key 'signatur'"):
        pcl_grasp.Pipeline(config=config)
    config.write_text("filters: [unclosed\n")
    with pytest.raises(pcl_grasp.ConfigError):
        pcl_grasp.Pipeline(config=config)


def test_bad_models_are_model_errors(tmp_path):
    (tmp_path / "not_a_bundle").mkdir()
    with pytest.raises(pcl_grasp.ModelError):
        pcl_grasp.Pipeline(model=tmp_path / "not_a_bundle")
    config = tmp_path / "no_model.yaml"
    config.write_text("signature: ours\n")  # no model: a pipeline without a classifier
    with pytest.raises(pcl_grasp.ModelError, match="no classifier"):
        pcl_grasp.Pipeline(config=config).classify(np.random.default_rng(1).random((100, 3)))
    shipped = pathlib.Path(pcl_grasp.default_config_path()).parent
    config.write_text(f"signature: esf\nmodel: {shipped}\n")  # trained on another signature
    with pytest.raises(pcl_grasp.ModelError):
        pcl_grasp.Pipeline(config=config)


def test_bad_signature_names_and_grippers_are_parameter_errors(mug_points):
    with pytest.raises(pcl_grasp.ParameterError, match="nope"):
        pcl_grasp.signature(mug_points, "nope")
    with pytest.raises(pcl_grasp.ParameterError, match="nope"):
        pcl_grasp.signature_entry_names("nope")
    with pytest.raises(pcl_grasp.ParameterError, match="max_opening"):
        pcl_grasp.GripperModel(max_opening=-0.01)
    gripper = pcl_grasp.GripperModel()
    gripper.palm_width = 0.01  # narrower than it opens
    with pytest.raises(pcl_grasp.ParameterError, match="palm_width"):
        pcl_grasp.Pipeline(gripper=gripper)


def test_wrong_argument_types_are_type_errors(pipeline, mug_points):
    with pytest.raises(TypeError):
        pipeline.classify(mug_points, (0, 0, 1))  # sensor_origin and up are keyword-only
    with pytest.raises(TypeError):
        pcl_grasp.load(42)
    with pytest.raises(TypeError):
        pcl_grasp.Pipeline(gripper="robotiq")
