// pcl_grasp.load and pcl_grasp.default_config_path.
#include "bindings.h"
#include "python_errors.h"
#include "python_values.h"

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/io/load_options.h>
#include <pcl_grasp/io/object_loader.h>
#include <pcl_grasp/pipeline/pipeline_config.h>

#include <pcl/point_types.h>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <variant>

namespace py = pybind11;

namespace pcl_grasp_python
{
namespace
{
using Cloud = pcl::PointCloud<pcl::PointXYZ>;

/** The cloud's x, y, z as a float32 (N, 3) array over the cloud's own memory (strides 16 and 4
 * bytes; the array keeps the cloud alive): no copy. */
py::array
pointsArray(Cloud::Ptr cloud)
{
  const auto owner = new Cloud::Ptr(std::move(cloud));
  const py::capsule keep_alive(owner, [](void* p) { delete static_cast<Cloud::Ptr*>(p); });
  Cloud& points = **owner;
  return py::array_t<float>({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}},
                            {static_cast<py::ssize_t>(sizeof(pcl::PointXYZ)),
                             static_cast<py::ssize_t>(sizeof(float))},
                            points.empty() ? nullptr : points.front().data, keep_alive);
}

py::object
load(const std::filesystem::path& path_argument, const std::variant<std::string, double>& units,
     const std::string& up, long long points, long long seed, bool return_sensor_origin)
{
  const std::string path = path_argument.string();
  requireExists(path);
  if (points < 1 || points > kMaxMeshPoints)
    throw pcl_grasp::ParameterError("load: points must be in [1, " +
                                    std::to_string(kMaxMeshPoints) + "], got " +
                                    std::to_string(points));
  if (seed < 0 || seed > static_cast<long long>(UINT32_MAX))
    throw pcl_grasp::ParameterError("load: seed must be in [0, 2^32 - 1], got " +
                                    std::to_string(seed));
  pcl_grasp::io::LoadOptions options;
  options.mesh_points = static_cast<std::size_t>(points);
  options.seed = static_cast<std::uint32_t>(seed);
  options.scale_to_m = unitScale(units);
  options.rotation = pcl_grasp::io::upAxisRotation(up);
  pcl_grasp::io::validateLoadOptions(options);

  Cloud::Ptr cloud;
  {
    const py::gil_scoped_release release;
    cloud = pcl_grasp::io::loadObject<pcl::PointXYZ>(path, options);
  }
  // As Pipeline::run reads a cloud's sensor_origin_: (0, 0, 0), PCL's default, is "not set".
  const Eigen::Vector3f origin = cloud->sensor_origin_.head<3>();
  const bool has_origin = origin.allFinite() && !origin.isZero(0.f);
  py::array array = pointsArray(std::move(cloud));
  if (!return_sensor_origin)
    return std::move(array);
  return py::make_tuple(array, has_origin ? py::object(toArray(origin)) : py::object(py::none()));
}
}  // namespace

void
bindIo(py::module_& m)
{
  m.def("load", &load, py::arg("path"), py::kw_only(), py::arg("units") = "m",
        py::arg("up") = "+Z", py::arg("points") = 5000, py::arg("seed") = 0,
        py::arg("return_sensor_origin") = false,
        "Loads an object file (PCD, PLY, OBJ, STL, OFF) as a float32 (N, 3) array in metres "
        "with +Z up: what pcl_grasp_classify reads from the file.\n\n"
        "A mesh is sampled by area into `points` points (seeded, so a seed always gives the "
        "same points); a point file gives its points, without those with a NaN or infinite "
        "coordinate. units: 'm', 'mm', 'cm' or a factor to metres; up: the file axis that "
        "points up ('+X', '-X', '+Y', '-Y', '+Z', '-Z'; the points are rotated so that it is "
        "+Z).\n\n"
        "The array is a view of the loaded cloud's memory (strides of 16 and 4 bytes, no "
        "copy); numpy.ascontiguousarray makes a packed copy if one is needed.\n\n"
        "return_sensor_origin=True returns (points, sensor_origin): the camera position of a "
        "PCD's VIEWPOINT, mapped as the points are (float64 (3,)), or None if the file has "
        "none; pass it to Pipeline.classify(points, sensor_origin=...).\n\n"
        "Raises FileNotFoundError for a path that does not exist, InputError (a ValueError) "
        "for a file that cannot be read, ParameterError (a ValueError) for bad options.");
  m.def(
      "default_config_path", [] { return pcl_grasp::defaultConfigPath(); },
      "The shipped pipeline configuration, models/default/pipeline.yaml: $PCL_GRASP_DEFAULT_CONFIG "
      "if set, else the installed one next to the library, else the source tree's.");
}

}  // namespace pcl_grasp_python
