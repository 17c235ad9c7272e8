#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/features/esf_signature_estimator.h>

#include <pcl/features/esf.h>
#include <pcl/pcl_config.h>

#include <Eigen/Core>

#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>

namespace pcl_grasp
{
namespace
{
// pcl::ESFEstimation scales the cloud into a sphere of this radius (GRIDSIZE_H, grid units) and
// redraws every triple whose squared Heron area is at most this (esf.hpp, computeESF).
constexpr float kEsfRadius = 32.f;
constexpr float kEsfMinSquaredArea = 0.001f;
constexpr int kProbeTriples = 1000;

pcl::PointCloud<pcl::PointXYZ>
finitePoints(const pcl::PointCloud<pcl::PointXYZ>& cloud)
{
  pcl::PointCloud<pcl::PointXYZ> out;
  out.reserve(cloud.size());
  for (const auto& p : cloud)
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
      out.push_back(p);
  return out;
}

/** The fraction of random triples that pass ESF's own tests (distinct, area above its threshold)
 * in ESF's scaled frame, from our own engine so that the caller's rand() state is not touched.
 * Returns 0 when the points are all identical. */
double
validTripleFraction(const pcl::PointCloud<pcl::PointXYZ>& points)
{
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : points)
    centroid += p.getVector3fMap().cast<double>();
  centroid /= static_cast<double>(points.size());
  double max_distance = 0.0;
  for (const auto& p : points)
    max_distance = std::max(max_distance, (p.getVector3fMap().cast<double>() - centroid).norm());
  if (!(max_distance > 0.0) || !std::isfinite(max_distance))
    return 0.0;
  const double scale = kEsfRadius / max_distance;
  auto scaled = [&](std::size_t i) {
    return Eigen::Vector3d((points[i].getVector3fMap().cast<double>() - centroid) * scale);
  };
  std::mt19937 engine(12345);
  std::uniform_int_distribution<std::size_t> pick(0, points.size() - 1);
  int valid = 0;
  for (int k = 0; k < kProbeTriples; ++k) {
    const std::size_t i1 = pick(engine), i2 = pick(engine), i3 = pick(engine);
    if (i1 == i2 || i1 == i3 || i2 == i3)
      continue;
    const Eigen::Vector3d p1 = scaled(i1), p2 = scaled(i2), p3 = scaled(i3);
    const double a = (p2 - p1).norm(), b = (p3 - p1).norm(), c = (p2 - p3).norm();
    const double s = 0.5 * (a + b + c);
    if (s * (s - a) * (s - b) * (s - c) > kEsfMinSquaredArea)
      ++valid;
  }
  return static_cast<double>(valid) / kProbeTriples;
}
}  // namespace

EsfSignatureEstimator::EsfSignatureEstimator(const Parameters& parameters)
  : parameters_(parameters)
{
  if (parameters_.min_points < 3)
    throw ParameterError(getClassName() + ": min_points must be at least 3, got " +
                         std::to_string(parameters_.min_points));
  if (!(parameters_.min_valid_triple_fraction > 0.0 &&
        parameters_.min_valid_triple_fraction <= 1.0))
    throw ParameterError(getClassName() + ": min_valid_triple_fraction must be in (0, 1], got " +
                         std::to_string(parameters_.min_valid_triple_fraction));
}

std::string
EsfSignatureEstimator::name() const
{
  return "esf";
}

std::vector<std::string>
EsfSignatureEstimator::entryNames() const
{
  std::vector<std::string> names;
  names.reserve(kSize);
  char buffer[16];
  for (std::size_t i = 0; i < kSize; ++i) {
    std::snprintf(buffer, sizeof(buffer), "esf_%03zu", i);
    names.emplace_back(buffer);
  }
  return names;
}

std::string
EsfSignatureEstimator::configuration() const
{
  std::ostringstream out;
  out << "esf(pcl::ESFEstimation PCL " << PCL_VERSION_PRETTY << ", min_points "
      << parameters_.min_points << ", min_valid_triple_fraction "
      << parameters_.min_valid_triple_fraction << ")";
  return out.str();
}

std::vector<float>
EsfSignatureEstimator::compute(const Cloud& cloud)
{
  if (cloud.empty())
    throw InputError(getClassName() + ": the input cloud is empty");
  const auto points = std::make_shared<Cloud>(finitePoints(cloud));
  if (points->size() < parameters_.min_points)
    throw InputError(getClassName() + ": " + std::to_string(points->size()) +
                     " finite points, at least " + std::to_string(parameters_.min_points) +
                     " needed");
  const double valid_fraction = validTripleFraction(*points);
  if (valid_fraction == 0.0) {
    bool identical = true;
    for (const auto& p : *points)
      identical = identical && p.getVector3fMap() == (*points)[0].getVector3fMap();
    if (identical)
      throw InputError(getClassName() + ": all " + std::to_string(points->size()) +
                       " points are identical");
  }
  if (valid_fraction < parameters_.min_valid_triple_fraction)
    throw InputError(getClassName() + ": degenerate cloud (collinear or nearly all points "
                     "coincide): " + std::to_string(valid_fraction) +
                     " of random triples span a triangle, at least " +
                     std::to_string(parameters_.min_valid_triple_fraction) + " needed");

  pcl::ESFEstimation<pcl::PointXYZ, pcl::ESFSignature640> esf;
  esf.setInputCloud(points);
  pcl::PointCloud<pcl::ESFSignature640> output;
  esf.compute(output);
  if (output.size() != 1)
    throw InputError(getClassName() + ": pcl::ESFEstimation gave no signature");
  std::vector<float> values(output[0].histogram, output[0].histogram + kSize);
  for (const float v : values)
    if (!std::isfinite(v))
      throw InputError(getClassName() + ": pcl::ESFEstimation gave a non-finite value");
  return values;
}

}  // namespace pcl_grasp
