"""Pipeline.classify on the points of a file gives pcl_grasp_classify's JSON line for that file."""

import numpy as np

import pcl_grasp
from conftest import classify_app, comparable, run_app, write_ascii_pcd


def test_meshes_give_the_apps_lines(objects, pipeline):
    kinds = list(objects)
    app_lines = classify_app(*[objects[k] for k in kinds])
    assert [line["file"] for line in app_lines] == [str(objects[k]) for k in kinds]
    for kind, app_line in zip(kinds, app_lines):
        result = pipeline.classify(pcl_grasp.load(objects[kind]))
        assert comparable(result.to_dict()) == comparable(app_line), kind
        assert result.label == kind  # the generated objects are what they are named


def test_to_dict_is_the_apps_json_line_key_for_key(objects, pipeline):
    app_line = classify_app(objects["mug"])[0]
    mine = pipeline.classify(pcl_grasp.load(objects["mug"])).to_dict()
    assert list(mine) == [key for key in app_line if key != "file"]
    assert list(mine["grasp"]) == list(app_line["grasp"])
    assert list(mine["timings_ms"]) == list(app_line["timings_ms"])


def test_attributes_hold_the_dicts_values(objects, pipeline):
    result = pipeline.classify(pcl_grasp.load(objects["mug"]))
    d = result.to_dict()
    assert result.label == d["class"] and result.rejected == d["rejected"]
    assert list(result.margins) == list(d["margins"]) == result.classes
    for name, margin in result.margins.items():
        assert abs(margin - d["margins"][name]) <= 1e-5 * max(1.0, abs(margin))
    g = result.grasp
    for key in ("position", "approach", "closing"):
        value = getattr(g, key)
        assert value.dtype == np.float64 and value.shape == (3,)
        np.testing.assert_allclose(value, d["grasp"][key], rtol=1e-5, atol=1e-6)
    assert abs(g.width - d["grasp"]["width"]) <= 1e-5 * max(1, g.width)
    assert (g.strategy, g.feasible) == (d["grasp"]["strategy"], d["grasp"]["feasible"])
    np.testing.assert_allclose(g.frame[:, 0], g.approach)
    np.testing.assert_allclose(g.frame[:, 2], np.cross(g.approach, g.closing), atol=1e-6)
    np.testing.assert_allclose(g.pose[:3, 3], g.position)
    assert list(result.timings_ms)[-1] == "total"
    assert result.warnings == d["warnings"]
    assert (result.input_points, result.filtered_points) == (d["points"]["input"],
                                                            d["points"]["filtered"])
    assert result.sensor_origin is None and d["sensor_origin"] is None
    assert result.sensor_origin_source == d["sensor_origin_source"] == "none"
    np.testing.assert_allclose(result.up, d["up"])
    assert result.aligned_points.shape == (result.filtered_points, 3)


def test_up_axis_and_units_as_the_apps_options(objects, pipeline, tmp_path):
    # The mug lying on its side with +Y up, in millimetres: the app's --up +Y --units mm.
    mug = np.asarray(pcl_grasp.load(objects["mug"]), dtype=np.float64)
    lying = np.stack([mug[:, 0], mug[:, 2], -mug[:, 1]], axis=1) * 1000.0
    path = tmp_path / "lying_mug_mm.pcd"
    write_ascii_pcd(path, lying)
    app_line = classify_app("--up", "+Y", "--units", "mm", path)[0]
    result = pipeline.classify(pcl_grasp.load(path, units="mm"), up="+Y")
    assert comparable(result.to_dict()) == comparable(app_line)
    assert result.label == "mug"
    # The grasp is in the file's frame: the same point of the mug as the upright one's.
    upright = pipeline.classify(mug)
    p = upright.grasp.position
    np.testing.assert_allclose(result.grasp.position, [p[0], p[2], -p[1]], atol=2e-3)
    np.testing.assert_allclose(pipeline.classify(pcl_grasp.load(path, units=0.001),
                                                 up=(0, 1, 0)).grasp.position,
                               result.grasp.position, atol=1e-6)


def test_partial_view_with_viewpoint(objects, pipeline, tmp_path):
    # A virtual Kinect view: a PCD whose VIEWPOINT is the camera; the app takes it from the file.
    run_app("pcl_grasp_scan", objects["mug"], "--views", "1", "--seed", "3", "-o",
            tmp_path / "view")
    (view,) = sorted(tmp_path.glob("view*.pcd"))
    app_line = classify_app(view)[0]
    assert app_line["sensor_origin_source"] == "file" and app_line["sensor_origin"] is not None
    points, origin = pcl_grasp.load(view, return_sensor_origin=True)
    result = pipeline.classify(points, sensor_origin=origin)
    mine = comparable(result.to_dict())
    assert mine.pop("sensor_origin_source") == "option"
    theirs = comparable(app_line)
    theirs.pop("sensor_origin_source")
    assert mine == theirs
    np.testing.assert_allclose(result.sensor_origin, origin, rtol=1e-6)


def test_nan_rows_are_dropped_as_the_app_drops_them(objects, pipeline, tmp_path):
    points = np.asarray(pcl_grasp.load(objects["bottle"]), dtype=np.float32)
    with_nan = np.insert(points, [0, 10, 10, 2500, len(points)], np.nan, axis=0)
    with_nan[10, 1] = 0.1  # a row with one NaN coordinate only
    camera = (0.6, -0.2, 0.4)
    path = tmp_path / "bottle_with_nan.pcd"
    write_ascii_pcd(path, with_nan, viewpoint=camera)
    app_line = classify_app(path)[0]
    assert app_line["warnings"][0] == "5 points with a NaN or infinite coordinate were dropped"
    result = pipeline.classify(with_nan, sensor_origin=camera)
    mine = comparable(result.to_dict())
    theirs = comparable(app_line)
    assert (mine.pop("sensor_origin_source"), theirs.pop("sensor_origin_source")) == ("option",
                                                                                      "file")
    assert mine == theirs
    assert result.input_points == len(points)


def test_classify_file_is_the_apps_line_exactly(objects, pipeline, tmp_path):
    run_app("pcl_grasp_scan", objects["bottle"], "--views", "1", "--seed", "5", "--organized",
            "-o", tmp_path / "view")
    (view,) = sorted(tmp_path.glob("view*.pcd"))
    mug = np.asarray(pcl_grasp.load(objects["mug"]), dtype=np.float64)
    lying_mm = tmp_path / "lying_mug_mm.pcd"
    write_ascii_pcd(lying_mm, np.stack([mug[:, 0], mug[:, 2], -mug[:, 1]], axis=1) * 1000.0,
                    viewpoint=(600.0, 50.0, 400.0))
    cases = [  # (the app's options, classify_file's keywords)
        ([objects["plate"]], dict()),
        (["--points", "3000", objects["plate"]], dict(points=3000)),
        ([view], dict()),  # organized, NaN for the misses; its VIEWPOINT
        (["--no-sensor-origin", view], dict(ignore_file_sensor_origin=True)),
        (["--sensor-origin", "0.3,0.6,0.2", view], dict(sensor_origin=(0.3, 0.6, 0.2))),
        (["--up", "+Y", "--units", "mm", lying_mm], dict(up="+Y", units="mm")),
    ]
    for arguments, keywords in cases:
        app_line = classify_app(*arguments)[0]
        mine = pipeline.classify_file(arguments[-1], **keywords).to_dict()
        assert comparable(mine) == comparable(app_line), arguments
    assert app_line["sensor_origin_source"] == "file"
    # The VIEWPOINT in millimetres reached the planner in metres, in the file's frame.
    np.testing.assert_allclose(app_line["sensor_origin"], (0.6, 0.05, 0.4), rtol=1e-6)
    assert classify_app(view)[0]["warnings"][0].endswith(
        "points with a NaN or infinite coordinate were dropped")
