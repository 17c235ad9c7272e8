"""pcl_grasp: what kind of household object a point cloud shows, and how to grasp it.

Numpy arrays in, classes and grasps out::

    import pcl_grasp

    pipeline = pcl_grasp.Pipeline()                 # the shipped configuration and model
    points = pcl_grasp.load("mug.ply")              # or any (N, 3) float32/float64 array, metres
    result = pipeline.classify(points)
    result.label                                    # 'bottle', 'plate', 'mug' or 'unknown'
    result.grasp.position, result.grasp.approach    # float64 (3,) arrays, in the points' frame
    result.to_dict()                                # pcl_grasp_classify's JSON line as a dict

Errors are pcl_grasp.Error (a RuntimeError) and its subclasses InputError and ParameterError
(also ValueErrors), ModelError and ConfigError; a missing file is FileNotFoundError.
See docs/python.md.
"""

from ._pcl_grasp import (
    ConfigError,
    Error,
    Grasp,
    GripperModel,
    InputError,
    ModelError,
    ParameterError,
    Pipeline,
    Result,
    SceneObject,
    SceneResult,
    Table,
    __version__,
    default_config_path,
    load,
    signature,
    signature_entry_names,
    signature_names,
)

__all__ = [
    "ConfigError",
    "Error",
    "Grasp",
    "GripperModel",
    "InputError",
    "ModelError",
    "ParameterError",
    "Pipeline",
    "Result",
    "SceneObject",
    "SceneResult",
    "Table",
    "__version__",
    "default_config_path",
    "load",
    "signature",
    "signature_entry_names",
    "signature_names",
]
