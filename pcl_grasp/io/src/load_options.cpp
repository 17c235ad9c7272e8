#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/io/load_options.h>

#include "reader_detail.h"

#include <Eigen/LU>

#include <cctype>
#include <cmath>
#include <limits>
#include <vector>

namespace pcl_grasp
{
namespace io
{
namespace
{
std::string
trim(const std::string& text)
{
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos)
    return {};
  const auto last = text.find_last_not_of(" \t\r\n");
  return text.substr(first, last - first + 1);
}

std::string
lower(std::string text)
{
  for (auto& c : text)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

/** count comma-separated finite numbers; ParameterError "<what> '<text>': ..." otherwise. */
std::vector<double>
parseNumbers(const std::string& text, std::size_t count, const std::string& what)
{
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    parts.push_back(trim(text.substr(start, comma == std::string::npos ? comma : comma - start)));
    if (comma == std::string::npos)
      break;
    start = comma + 1;
  }
  if (parts.size() != count)
    throw ParameterError(what + " " + detail::quote(text) + ": expected " +
                         std::to_string(count) + " comma-separated numbers, found " +
                         std::to_string(parts.size()));
  std::vector<double> values(count);
  for (std::size_t k = 0; k < count; ++k)
    if (!detail::parseDouble(parts[k], values[k]) || !std::isfinite(values[k]))
      throw ParameterError(what + " " + detail::quote(text) + ": entry " + std::to_string(k) +
                           " " + detail::quote(parts[k]) + " is not a finite number");
  return values;
}

// Largest deviation of R * R^T from the identity; det must be about +1 for a proper rotation.
bool
isRotation(const Eigen::Matrix3f& r, double tolerance)
{
  if (!r.allFinite())
    return false;
  const Eigen::Matrix3d rd = r.cast<double>();
  const double deviation =
      (rd * rd.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  return deviation <= tolerance && std::fabs(rd.determinant() - 1.0) <= 3.0 * tolerance;
}
}  // namespace

double
parseUnitScale(const std::string& units)
{
  const std::string text = lower(trim(units));
  if (text == "m")
    return 1.0;
  if (text == "mm")
    return 0.001;
  if (text == "cm")
    return 0.01;
  double value = 0.0;
  if (detail::parseDouble(text, value) && std::isfinite(value) && value > 0.0)
    return value;
  throw ParameterError("unit scale " + detail::quote(units) +
                       ": expected m, mm, cm or a positive number of metres per file unit");
}

Eigen::Matrix3f
upAxisRotation(const std::string& up)
{
  std::string text = trim(up);
  for (auto& c : text)
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (text.size() == 1)
    text = "+" + text;
  if (text.size() != 2 || (text[0] != '+' && text[0] != '-') ||
      (text[1] != 'X' && text[1] != 'Y' && text[1] != 'Z'))
    throw ParameterError("up axis " + detail::quote(up) + ": expected +X, -X, +Y, -Y, +Z or -Z");
  const int axis = text[1] - 'X';
  const Eigen::Vector3f c = (text[0] == '+' ? 1.f : -1.f) * Eigen::Vector3f::Unit(axis);
  // The file's X stays the new X (or Y does, when X is up), as in the manifest's R column.
  const Eigen::Vector3f a = axis == 0 ? Eigen::Vector3f::UnitY() : Eigen::Vector3f::UnitX();
  Eigen::Matrix3f r;
  r.row(0) = a.transpose();
  r.row(1) = c.cross(a).transpose();
  r.row(2) = c.transpose();
  return r;
}

Eigen::Matrix3f
parseRotation(const std::string& nine)
{
  const std::vector<double> values = parseNumbers(nine, 9, "rotation");
  Eigen::Matrix3f r;
  for (int k = 0; k < 9; ++k)
    r(k / 3, k % 3) = static_cast<float>(values[k]);
  if (!isRotation(r, 1e-3))
    throw ParameterError("rotation " + detail::quote(nine) +
                         ": not a rotation (rows must be orthonormal within 1e-3, determinant +1)");
  return r;
}

Eigen::Vector3f
parseVector3(const std::string& text, const std::string& what)
{
  const std::vector<double> values = parseNumbers(text, 3, what);
  const Eigen::Vector3d v(values[0], values[1], values[2]);
  if (v.cwiseAbs().maxCoeff() > std::numeric_limits<float>::max())
    throw ParameterError(what + " " + detail::quote(text) + ": beyond the range of a float");
  return v.cast<float>();
}

Eigen::Vector3f
parseUpDirection(const std::string& up)
{
  if (up.find(',') == std::string::npos)
    return upAxisRotation(up).row(2).transpose();
  const Eigen::Vector3f v = parseVector3(up, "up direction");
  const double length = v.cast<double>().norm();
  if (!(length > 1e-6))
    throw ParameterError("up direction " + detail::quote(up) + ": has no length");
  return (v.cast<double>() / length).cast<float>();
}

void
validateLoadOptions(const LoadOptions& options)
{
  if (!(options.scale_to_m > 0.0) || !std::isfinite(options.scale_to_m))
    throw ParameterError("LoadOptions::scale_to_m must be a positive finite number, got " +
                         std::to_string(options.scale_to_m));
  if (!isRotation(options.rotation, 1e-3))
    throw ParameterError("LoadOptions::rotation must be a proper rotation (orthonormal within "
                         "1e-3, determinant +1)");
  if (options.mesh_points == 0)
    throw ParameterError("LoadOptions::mesh_points must be > 0");
}

void
transformGeometry(Geometry& geometry, const LoadOptions& options)
{
  const Eigen::Matrix3d r = options.rotation.cast<double>();
  const Eigen::Matrix3d m = options.scale_to_m * r;
  for (auto& p : geometry.points)
    p = (m * p.cast<double>()).cast<float>();
  for (auto& n : geometry.normals)
    n = (r * n.cast<double>()).cast<float>();
  if (geometry.viewpoint) {
    Viewpoint& viewpoint = *geometry.viewpoint;
    viewpoint.origin = (m * viewpoint.origin.cast<double>()).cast<float>();
    const Eigen::Matrix3d orientation = viewpoint.orientation.toRotationMatrix().cast<double>();
    viewpoint.orientation = Eigen::Quaternionf((r * orientation).cast<float>()).normalized();
  }
}

}  // namespace io
}  // namespace pcl_grasp
