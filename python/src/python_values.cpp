#include "python_values.h"

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/io/load_options.h>

#include <string>

namespace py = pybind11;
using namespace pybind11::literals;

namespace pcl_grasp_python
{
py::array_t<double>
toArray(const Eigen::Vector3f& v)
{
  py::array_t<double> out(3);
  auto r = out.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < 3; ++i)
    r(i) = v[i];
  return out;
}

namespace
{
template <typename Matrix>
py::array_t<double>
matrixToArray(const Matrix& m)
{
  py::array_t<double> out({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())});
  auto r = out.template mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < m.rows(); ++i)
    for (py::ssize_t j = 0; j < m.cols(); ++j)
      r(i, j) = m(i, j);
  return out;
}
}  // namespace

py::array_t<double>
toArray(const Eigen::Matrix3f& m)
{
  return matrixToArray(m);
}

py::array_t<double>
toArray(const Eigen::Matrix4f& m)
{
  return matrixToArray(m);
}

std::optional<Eigen::Vector3f>
optionalVector3(const py::handle& value, const char* what)
{
  if (value.is_none())
    return std::nullopt;
  const std::string expected = std::string(what) + ": expected three numbers (x, y, z) or None";
  if (py::isinstance<py::str>(value) || py::isinstance<py::bytes>(value))
    throw pcl_grasp::ParameterError(expected + ", got a string");
  py::array_t<double> array;
  try {
    array = py::module_::import("numpy").attr("asarray")(value, "dtype"_a = "float64");
  }
  catch (const py::error_already_set& e) {
    throw pcl_grasp::ParameterError(expected + " (" + e.what() + ")");
  }
  if (array.ndim() != 1 || array.shape(0) != 3)
    throw pcl_grasp::ParameterError(expected + ", got " + std::to_string(array.size()) +
                                    " values in " + std::to_string(array.ndim()) + " dimensions");
  const auto r = array.unchecked<1>();
  return Eigen::Vector3f(static_cast<float>(r(0)), static_cast<float>(r(1)),
                         static_cast<float>(r(2)));
}

std::optional<Eigen::Quaternionf>
optionalOrientation(const py::handle& value, const char* what)
{
  if (value.is_none())
    return std::nullopt;
  const std::string expected = std::string(what) +
                               ": expected a quaternion (w, x, y, z), a 3x3 rotation matrix or "
                               "None";
  if (py::isinstance<py::str>(value) || py::isinstance<py::bytes>(value))
    throw pcl_grasp::ParameterError(expected + ", got a string");
  py::array_t<double> array;
  try {
    array = py::module_::import("numpy").attr("asarray")(value, "dtype"_a = "float64");
  }
  catch (const py::error_already_set& e) {
    throw pcl_grasp::ParameterError(expected + " (" + e.what() + ")");
  }
  if (array.ndim() == 1 && array.shape(0) == 4) {
    const auto r = array.unchecked<1>();
    const Eigen::Quaterniond q(r(0), r(1), r(2), r(3));
    if (!q.coeffs().allFinite() || q.norm() < 1e-6)
      throw pcl_grasp::ParameterError(std::string(what) +
                                      ": the quaternion must be finite and not zero");
    return q.normalized().cast<float>();
  }
  if (array.ndim() == 2 && array.shape(0) == 3 && array.shape(1) == 3) {
    const auto r = array.unchecked<2>();
    Eigen::Matrix3d m;
    for (py::ssize_t i = 0; i < 3; ++i)
      for (py::ssize_t j = 0; j < 3; ++j)
        m(i, j) = r(i, j);
    if (!m.allFinite() || !(m.transpose() * m).isIdentity(1e-4) || m.determinant() <= 0.0)
      throw pcl_grasp::ParameterError(std::string(what) +
                                      ": the 3x3 matrix is not a rotation (orthonormal, "
                                      "determinant 1)");
    return Eigen::Quaterniond(m).normalized().cast<float>();
  }
  throw pcl_grasp::ParameterError(expected + ", got " + std::to_string(array.size()) +
                                  " values in " + std::to_string(array.ndim()) + " dimensions");
}

Eigen::Vector3f
upDirection(const py::handle& value, const char* what)
{
  if (py::isinstance<py::str>(value)) {
    try {
      return pcl_grasp::io::parseUpDirection(value.cast<std::string>());
    }
    catch (const pcl_grasp::ParameterError& e) {
      throw pcl_grasp::ParameterError(std::string(what) + ": " + e.what());
    }
  }
  const auto up = optionalVector3(value, what);
  if (!up)
    throw pcl_grasp::ParameterError(std::string(what) + ": expected an axis name such as '+Z' "
                                                        "or three numbers, got None");
  return *up;
}

double
unitScale(const std::variant<std::string, double>& units)
{
  if (const auto* name = std::get_if<std::string>(&units))
    return pcl_grasp::io::parseUnitScale(*name);
  return std::get<double>(units);
}

}  // namespace pcl_grasp_python
