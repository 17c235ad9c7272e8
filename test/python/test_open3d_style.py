"""The Open3D way of handing points over, np.asarray(pcd.points), with only numpy: a stand-in for
open3d.geometry.PointCloud whose .points converts to a float64 (N, 3) array as Open3D's
Vector3dVector does."""

import numpy as np

import pcl_grasp
from conftest import comparable


class Vector3dVector:
    """What Open3D's points container gives numpy: a float64 (N, 3) C-order array."""

    def __init__(self, values):
        self._values = np.array(values, dtype=np.float64)

    def __array__(self, dtype=None):
        return self._values if dtype is None else self._values.astype(dtype)

    def __len__(self):
        return len(self._values)


class PointCloud:
    def __init__(self, points):
        self.points = Vector3dVector(points)


def test_an_open3d_point_cloud(objects, pipeline):
    pcd = PointCloud(pcl_grasp.load(objects["mug"]))     # o3d.io.read_point_cloud("mug.ply")

    points = np.asarray(pcd.points)
    assert points.dtype == np.float64 and points.flags["C_CONTIGUOUS"]
    result = pipeline.classify(points)
    assert result.label == "mug"
    gripper_pose = result.grasp.pose                     # 4x4, e.g. for a motion planner
    assert gripper_pose.shape == (4, 4)
    np.testing.assert_allclose(gripper_pose[:3, 3], result.grasp.position)
    np.testing.assert_allclose(np.linalg.det(gripper_pose[:3, :3]), 1.0, atol=1e-5)

    # The container itself is accepted too (numpy.asarray is applied to it).
    assert comparable(pipeline.classify(pcd.points).to_dict()) == comparable(result.to_dict())
