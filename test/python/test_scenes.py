"""Pipeline.classify_scene on whole frames gives pcl_grasp_classify --scene's JSON line for the
same frame written as a PCD. The frames are made here: a table with two cylinders (a bottle and a
can) scanned by pcl_grasp_scan's virtual Kinect, so where each object is, is known."""

import pathlib
import threading

import numpy as np
import pytest

import pcl_grasp
from conftest import classify_app, released_while, run_app

BOTTLE = dict(centre=(0.12, 0.05), radius=0.035, height=0.2)
CAN = dict(centre=(-0.1, -0.08), radius=0.06, height=0.09)
WIDTH, HEIGHT = 320, 240


def cylinder_mesh(centre, radius, height, segments=48):
    angle = np.linspace(0, 2 * np.pi, segments, endpoint=False)
    ring = np.stack([radius * np.cos(angle), radius * np.sin(angle)], axis=1)
    vertices = np.vstack([np.c_[ring, np.zeros(segments)], np.c_[ring, np.full(segments, height)],
                          [[0, 0, 0], [0, 0, height]]]) + [centre[0], centre[1], 0]
    faces = []
    for i in range(segments):
        j = (i + 1) % segments
        faces += [(i, j, segments + j), (i, segments + j, segments + i),
                  (2 * segments, j, i), (2 * segments + 1, segments + i, segments + j)]
    return vertices, np.array(faces)


def write_ply(path, meshes):
    vertices, faces, offset = [], [], 0
    for v, f in meshes:
        vertices.append(v)
        faces.append(f + offset)
        offset += len(v)
    v, f = np.vstack(vertices), np.vstack(faces)
    header = ["ply", "format ascii 1.0", f"element vertex {len(v)}", "property float x",
              "property float y", "property float z", f"element face {len(f)}",
              "property list uchar int vertex_indices", "end_header"]
    body = [f"{x:.6f} {y:.6f} {z:.6f}" for x, y, z in v] + [f"3 {a} {b} {c}" for a, b, c in f]
    pathlib.Path(path).write_text("\n".join(header + body) + "\n")


def read_binary_pcd(path):
    """x y z float32 of a binary PCD as (H, W, 3), and its VIEWPOINT (7 numbers)."""
    data = pathlib.Path(path).read_bytes()
    end = data.index(b"DATA binary\n") + len(b"DATA binary\n")
    header = dict(line.split(" ", 1) for line in data[:end].decode().splitlines()
                  if line and not line.startswith("#"))
    assert header["FIELDS"] == "x y z", header
    width, height = int(header["WIDTH"]), int(header["HEIGHT"])
    points = np.frombuffer(data[end:end + width * height * 12], dtype="<f4")
    return points.reshape(height, width, 3).copy(), [float(v) for v in header["VIEWPOINT"].split()]


def write_binary_pcd(path, points, viewpoint=(0, 0, 0, 1, 0, 0, 0)):
    """(H, W, 3) organized or (N, 3) points as a binary PCD (float32, exact)."""
    points = np.asarray(points, dtype="<f4")
    height, width = (points.shape[0], points.shape[1]) if points.ndim == 3 else (1, len(points))
    vp = " ".join(repr(float(v)) for v in viewpoint)
    header = (f"# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
              f"WIDTH {width}\nHEIGHT {height}\nVIEWPOINT {vp}\nPOINTS {width * height}\n"
              f"DATA binary\n")
    pathlib.Path(path).write_bytes(header.encode() + points.tobytes())


def rotation(qw, qx, qy, qz):
    return np.array([
        [1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - qz * qw), 2 * (qx * qz + qy * qw)],
        [2 * (qx * qy + qz * qw), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz - qx * qw)],
        [2 * (qx * qz - qy * qw), 2 * (qy * qz + qx * qw), 1 - 2 * (qx * qx + qy * qy)]])


@pytest.fixture(scope="module")
def frame(tmp_path_factory):
    """The scanned frame: world (H, W, 3) (+Z up, table on z = 0, NaN for misses), the camera
    pose (position, rotation camera -> world), the frame in the camera's own coordinates (+Y down,
    as a Kinect driver gives it) and the PCD files of both."""
    folder = tmp_path_factory.mktemp("scene")
    table = (np.array([[-0.4, -0.4, 0], [0.4, -0.4, 0], [0.4, 0.4, 0], [-0.4, 0.4, 0]]),
             np.array([(0, 1, 2), (0, 2, 3)]))
    write_ply(folder / "scene.ply", [table, cylinder_mesh(**BOTTLE), cylinder_mesh(**CAN)])
    run_app("pcl_grasp_scan", folder / "scene.ply", "-o", folder / "view", "--views", "1",
            "--seed", "3", "--organized", "--width", WIDTH, "--height", HEIGHT, "--fx", 262.5,
            "--fy", 262.5, "--elevation-min", 35, "--elevation-max", 45, "--distance-min", 0.8,
            "--distance-max", 0.9)
    world, viewpoint = read_binary_pcd(folder / "view_000.pcd")
    position, to_world = np.array(viewpoint[:3]), rotation(*viewpoint[3:])
    camera = ((world.reshape(-1, 3).astype(np.float64) - position) @ to_world).astype(np.float32)
    camera = camera.reshape(world.shape)
    write_binary_pcd(folder / "camera.pcd", camera)
    return dict(world=world, position=position, orientation=viewpoint[3:], to_world=to_world,
                camera=camera,
                world_pcd=folder / "view_000.pcd", camera_pcd=folder / "camera.pcd",
                folder=folder)


def comparable(scene_dict):
    out = dict(scene_dict)
    out.pop("file", None)
    out["timings_ms"] = list(out["timings_ms"])
    return out


def test_a_camera_frame_gives_the_apps_line(frame, pipeline):
    app_line = classify_app("--scene", "--indices", frame["camera_pcd"])[0]
    result = pipeline.classify_scene(frame["camera"])
    assert comparable(result.to_dict(indices=True)) == comparable(app_line)
    assert list(result.to_dict()["objects"][0]) == [k for k in app_line["objects"][0]
                                                    if k != "indices"]
    assert result.organized and result.input_points == WIDTH * HEIGHT
    assert result.finite_points == np.isfinite(frame["camera"]).all(axis=2).sum()


def test_the_objects_are_where_the_scene_put_them(frame, pipeline):
    result = pipeline.classify_scene(frame["camera"])
    assert result.table.found and len(result.objects) == 2, result.warnings
    world = frame["world"].reshape(-1, 3)
    for obj, truth in zip(sorted(result.objects, key=lambda o: -o.height_m), (BOTTLE, CAN)):
        rows, columns = np.unravel_index(obj.indices, (HEIGHT, WIDTH))
        points = frame["world"][rows, columns]
        # Every point is on this cylinder's side or top (the table is z = 0).
        radial = np.hypot(points[:, 0] - truth["centre"][0], points[:, 1] - truth["centre"][1])
        assert (radial <= truth["radius"] + 1e-3).all() and (points[:, 2] > 1e-3).all()
        on_it = (np.hypot(world[:, 0] - truth["centre"][0], world[:, 1] - truth["centre"][1])
                 <= truth["radius"] + 1e-3) & (world[:, 2] > 0.011)
        assert np.isin(np.flatnonzero(on_it), obj.indices).mean() > 0.95
        assert obj.height_m == pytest.approx(truth["height"], abs=0.005)
        # The centroid and the grasp are in the camera's frame: mapped to the world, on the object.
        centroid = frame["to_world"] @ obj.centroid + frame["position"]
        np.testing.assert_allclose(centroid, points.mean(axis=0), atol=1e-4)
        assert obj.has_grasp, obj.warnings
        grasp = frame["to_world"] @ obj.grasp.position + frame["position"]
        assert np.hypot(*(grasp[:2] - truth["centre"])) < truth["radius"] + 0.01
        assert 0 < grasp[2] < truth["height"] + 0.01


def test_a_frame_in_another_frame_with_its_camera_and_up(frame, pipeline):
    # The scanner's world frame (+Z up), the camera's pose in the PCD's VIEWPOINT: the app's
    # --up +Z; the pose as a quaternion (w, x, y, z) or as a rotation matrix.
    app_line = classify_app("--scene", "--indices", "--up", "+Z", frame["world_pcd"])[0]
    result = pipeline.classify_scene(frame["world"], sensor_origin=frame["position"],
                                     sensor_orientation=frame["orientation"], up="+Z")
    assert comparable(result.to_dict(indices=True)) == comparable(app_line)
    by_matrix = pipeline.classify_scene(frame["world"], sensor_origin=frame["position"],
                                        sensor_orientation=frame["to_world"], up=(0, 0, 1))
    assert comparable(by_matrix.to_dict(indices=True)) == comparable(app_line)
    assert len(result.objects) == 2
    np.testing.assert_allclose(result.sensor_origin, frame["position"], atol=1e-6)
    np.testing.assert_allclose(result.table.normal, (0, 0, 1), atol=1e-3)


def test_an_unorganized_frame_gives_the_apps_line(frame, pipeline, tmp_path):
    points = frame["camera"].reshape(-1, 3)
    points = points[np.isfinite(points).all(axis=1)]
    write_binary_pcd(tmp_path / "unorganized.pcd", points)
    app_line = classify_app("--scene", "--indices", tmp_path / "unorganized.pcd")[0]
    result = pipeline.classify_scene(points)
    assert comparable(result.to_dict(indices=True)) == comparable(app_line)
    assert not result.organized and len(result.objects) == 2
    for obj in result.objects:  # indices are the array's rows
        np.testing.assert_allclose(points[obj.indices].mean(axis=0), obj.centroid, atol=1e-4)


def test_every_dtype_and_order_of_a_frame(frame, pipeline):
    expected = comparable(pipeline.classify_scene(frame["camera"]).to_dict(indices=True))
    camera64 = frame["camera"].astype(np.float64)
    padded = np.concatenate([frame["camera"], np.ones((HEIGHT, WIDTH, 1), np.float32)], axis=2)
    for name, array in [("float32 Fortran", np.asfortranarray(frame["camera"])),
                        ("float64 C", camera64), ("float64 Fortran", np.asfortranarray(camera64)),
                        ("float32 (H, W, 4)[..., :3]", padded[..., :3])]:
        got = comparable(pipeline.classify_scene(array).to_dict(indices=True))
        assert got == expected, name


def test_the_object_results(frame, pipeline):
    result = pipeline.classify_scene(frame["camera"])
    for obj in result.objects:
        assert obj.classified and obj.error is None
        assert obj.label in result.objects[0].result.classes + ["unknown"]
        assert obj.label == obj.result.label and obj.margins == obj.result.margins
        assert obj.points == len(obj.indices) and obj.indices.dtype == np.int64
        assert (np.diff(obj.indices) > 0).all()
    assert list(result.timings_ms)[-1] == "total"
    assert "SceneResult(" in repr(result) and "SceneObject(" in repr(result.objects[0])


@pytest.mark.parametrize("points, message", [
    (np.zeros((4, 5, 4), np.float32), r"expected an \(H, W, 3\) organized frame or an \(N, 3\)"),
    (np.zeros((4, 5, 3), np.int32), "expected float32 or float64 values, got int32"),
    (np.zeros((0, 3)), "empty"),
    (np.zeros((3,)), r"got shape \(3,\)"),
])
def test_bad_frames_are_input_errors(pipeline, points, message):
    with pytest.raises(pcl_grasp.InputError, match=message):
        pipeline.classify_scene(points)


def test_a_bad_scene_section_is_a_config_error(tmp_path):
    config = tmp_path / "pipeline.yaml"
    model = pathlib.Path(pcl_grasp.default_config_path()).parent
    config.write_text(f"signature: ours\nmodel: {model}\n"
                      "scene:\n  objects: {min_cluster_points: 0}\n")
    with pytest.raises(pcl_grasp.ConfigError, match="min_cluster_points must be >= 1"):
        pcl_grasp.Pipeline(config)


def test_frames_out_of_range_or_without_a_table(frame, pipeline):
    far = frame["camera"].copy()
    far[100, 100] = (0, 0, 1e6)
    with pytest.raises(pcl_grasp.InputError, match=r"point 32100 lies beyond"):
        pipeline.classify_scene(far)
    with pytest.raises(pcl_grasp.InputError, match="sensor origin"):
        pipeline.classify_scene(frame["camera"], sensor_origin=(np.nan, 0, 0))
    with pytest.raises(pcl_grasp.ParameterError, match="sensor_origin"):
        pipeline.classify_scene(frame["camera"], sensor_origin=(1, 2))
    with pytest.raises(pcl_grasp.ParameterError, match="sensor_orientation: the 3x3 matrix is not"):
        pipeline.classify_scene(frame["camera"], sensor_orientation=np.eye(3) * 2)
    with pytest.raises(pcl_grasp.ParameterError, match="quaternion must be finite and not zero"):
        pipeline.classify_scene(frame["camera"], sensor_orientation=(0, 0, 0, 0))
    with pytest.raises(pcl_grasp.ParameterError, match=r"expected a quaternion \(w, x, y, z\)"):
        pipeline.classify_scene(frame["camera"], sensor_orientation=(1, 0, 0))
    nothing = pipeline.classify_scene(np.full((HEIGHT, WIDTH, 3), np.nan, np.float32))
    assert not nothing.table.found and nothing.objects == [] and nothing.warnings


def test_two_threads_with_a_pipeline_each(frame):
    expected = comparable(pcl_grasp.Pipeline().classify_scene(frame["camera"]).to_dict())
    pipelines = [pcl_grasp.Pipeline(), pcl_grasp.Pipeline()]
    barrier = threading.Barrier(2)
    outputs, errors = [[], []], []

    def target(i):
        try:
            barrier.wait()
            for _ in range(3):
                result = pipelines[i].classify_scene(frame["camera"])
                outputs[i].append(comparable(result.to_dict()))
        except BaseException as e:  # reported below, not lost in the thread
            errors.append(e)

    threads = [threading.Thread(target=target, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors, errors
    assert outputs == [[expected] * 3] * 2


def test_the_gil_is_released_while_a_frame_is_classified(frame, pipeline):
    assert released_while(lambda: pipeline.classify_scene(frame["camera"]))
