#pragma once

#include <pybind11/numpy.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <variant>

namespace pcl_grasp_python
{
/** A float64 array of shape (3,). */
pybind11::array_t<double>
toArray(const Eigen::Vector3f& v);

/** A float64 array of shape (rows, cols), in the matrix's own row and column order. */
pybind11::array_t<double>
toArray(const Eigen::Matrix3f& m);
pybind11::array_t<double>
toArray(const Eigen::Matrix4f& m);

/** Three finite or non-finite numbers (any sequence or array of 3 numbers; what the library
 * checks is left to it); None gives nullopt. Throws pcl_grasp::ParameterError "<what>: ..." for
 * anything else. GIL held. */
std::optional<Eigen::Vector3f>
optionalVector3(const pybind11::handle& value, const char* what);

/** A camera's orientation (camera -> points' frame): a quaternion (w, x, y, z), as PCL's VIEWPOINT
 * and sensor_orientation_ give it, or a 3x3 rotation matrix; None gives nullopt. Throws
 * pcl_grasp::ParameterError for anything else, a zero or non-finite quaternion, or a matrix that
 * is not a rotation. GIL held. */
std::optional<Eigen::Quaternionf>
optionalOrientation(const pybind11::handle& value, const char* what);

/** An up direction: an axis name such as "+Y", the text "x,y,z" (io::parseUpDirection), or a
 * sequence of three numbers. Throws pcl_grasp::ParameterError otherwise (a zero or non-finite
 * vector is left to the alignment, which refuses it). GIL held. */
Eigen::Vector3f
upDirection(const pybind11::handle& value, const char* what);

/** Most points load() and classify_file() sample from a mesh (pcl_grasp_features' bound). */
constexpr long long kMaxMeshPoints = 100000000;

/** units: a name io::parseUnitScale takes ("m", "mm", "cm", "0.0254") or a factor to metres (the
 * factor is checked by io::validateLoadOptions). */
double
unitScale(const std::variant<std::string, double>& units);

}  // namespace pcl_grasp_python
