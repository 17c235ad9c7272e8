#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/features/vfh_signature_estimator.h>

#include <pcl/common/centroid.h>
#include <pcl/common/common.h>
#include <pcl/features/normal_3d.h>
#include <pcl/features/vfh.h>
#include <pcl/search/kdtree.h>

#include <cmath>
#include <cstdio>
#include <sstream>

namespace pcl_grasp
{
VfhSignatureEstimator::VfhSignatureEstimator(const Parameters& parameters)
  : parameters_(parameters)
{
  if (!(parameters_.normal_radius_fraction > 0.0 && parameters_.normal_radius_fraction <= 1.0))
    throw ParameterError(getClassName() + ": normal_radius_fraction must be in (0, 1], got " +
                         std::to_string(parameters_.normal_radius_fraction));
  if (!parameters_.default_view_direction.allFinite() ||
      parameters_.default_view_direction.isZero(0.f))
    throw ParameterError(getClassName() + ": default_view_direction must be finite and non-zero");
  if (!(parameters_.default_view_distance > 0.0 && std::isfinite(parameters_.default_view_distance)))
    throw ParameterError(getClassName() + ": default_view_distance must be positive, got " +
                         std::to_string(parameters_.default_view_distance));
  if (parameters_.min_points < 3)
    throw ParameterError(getClassName() + ": min_points must be at least 3, got " +
                         std::to_string(parameters_.min_points));
}

std::string
VfhSignatureEstimator::name() const
{
  return "vfh";
}

std::vector<std::string>
VfhSignatureEstimator::entryNames() const
{
  std::vector<std::string> names;
  names.reserve(kSize);
  char buffer[16];
  for (std::size_t i = 0; i < kSize; ++i) {
    std::snprintf(buffer, sizeof(buffer), "vfh_%03zu", i);
    names.emplace_back(buffer);
  }
  return names;
}

std::string
VfhSignatureEstimator::configuration() const
{
  std::ostringstream out;
  const Eigen::Vector3f& v = parameters_.default_view_direction;
  out << "vfh(pcl::VFHEstimation, normalize_bins, normal_radius_fraction "
      << parameters_.normal_radius_fraction << ", use_sensor_origin "
      << (parameters_.use_sensor_origin ? "true" : "false") << ", default_view_direction " << v.x()
      << "," << v.y() << "," << v.z() << ", default_view_distance "
      << parameters_.default_view_distance << ", min_points " << parameters_.min_points << ")";
  return out.str();
}

std::vector<float>
VfhSignatureEstimator::compute(const Cloud& cloud)
{
  dropped_points_ = 0;
  if (cloud.empty())
    throw InputError(getClassName() + ": the input cloud is empty");
  auto points = std::make_shared<Cloud>();
  points->reserve(cloud.size());
  for (const auto& p : cloud)
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
      points->push_back(p);
  if (points->size() < parameters_.min_points)
    throw InputError(getClassName() + ": " + std::to_string(points->size()) +
                     " finite points, at least " + std::to_string(parameters_.min_points) +
                     " needed");

  Eigen::Vector4f lo, hi;
  pcl::getMinMax3D(*points, lo, hi);
  const double diagonal = (hi - lo).head<3>().cast<double>().norm();
  if (!(diagonal > 0.0) || !std::isfinite(diagonal))
    throw InputError(getClassName() + ": the points have no extent (all identical)");

  const Eigen::Vector3d centre = (0.5 * (lo + hi)).head<3>().cast<double>();
  Eigen::Vector3f viewpoint =
      (centre + parameters_.default_view_distance * diagonal *
                    parameters_.default_view_direction.cast<double>().normalized())
          .cast<float>();
  const Eigen::Vector3f origin = cloud.sensor_origin_.head<3>();
  if (parameters_.use_sensor_origin && origin.allFinite() && !origin.isZero(0.f))
    viewpoint = origin;

  auto tree = std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> normal_estimation;
  normal_estimation.setInputCloud(points);
  normal_estimation.setSearchMethod(tree);
  normal_estimation.setRadiusSearch(parameters_.normal_radius_fraction * diagonal);
  normal_estimation.setViewPoint(viewpoint.x(), viewpoint.y(), viewpoint.z());
  pcl::PointCloud<pcl::Normal> normals;
  normal_estimation.compute(normals);
  if (normals.size() != points->size())
    throw InputError(getClassName() + ": pcl::NormalEstimation gave no normals");

  // An undefined normal (too few neighbours, a degenerate neighbourhood) would put NaN into the
  // normal centroid and the viewpoint histogram.
  auto kept_points = std::make_shared<Cloud>();
  auto kept_normals = std::make_shared<pcl::PointCloud<pcl::Normal>>();
  kept_points->reserve(points->size());
  kept_normals->reserve(points->size());
  for (std::size_t i = 0; i < points->size(); ++i) {
    const auto& n = normals[i];
    if (std::isfinite(n.normal_x) && std::isfinite(n.normal_y) && std::isfinite(n.normal_z)) {
      kept_points->push_back((*points)[i]);
      kept_normals->push_back(n);
    }
  }
  dropped_points_ = points->size() - kept_points->size();
  if (kept_points->size() < parameters_.min_points)
    throw InputError(getClassName() + ": " + std::to_string(kept_points->size()) +
                     " points with a defined normal, at least " +
                     std::to_string(parameters_.min_points) +
                     " needed (collinear or too sparse for normal_radius_fraction " +
                     std::to_string(parameters_.normal_radius_fraction) + ")");

  pcl::VFHEstimation<pcl::PointXYZ, pcl::Normal, pcl::VFHSignature308> vfh;
  vfh.setInputCloud(kept_points);
  vfh.setInputNormals(kept_normals);
  vfh.setSearchMethod(tree);
  vfh.setViewPoint(viewpoint.x(), viewpoint.y(), viewpoint.z());
  vfh.setNormalizeBins(true);
  vfh.setNormalizeDistance(false);
  vfh.setFillSizeComponent(false);
  vfh.setUseGivenNormal(false);
  // PCL's own centroid has w = 1, which it keeps in (viewpoint - centroid) before normalising:
  // the viewpoint histogram then depends on the units (compressed toward alpha = 0.5 in metres).
  // The same centroid handed in with w = 0 gives the plain 3D direction.
  Eigen::Vector4f centroid;
  pcl::compute3DCentroid(*kept_points, centroid);
  vfh.setCentroidToUse(centroid.head<3>());
  vfh.setUseGivenCentroid(true);
  pcl::PointCloud<pcl::VFHSignature308> output;
  vfh.compute(output);
  if (output.size() != 1)
    throw InputError(getClassName() + ": pcl::VFHEstimation gave no signature");
  std::vector<float> values(output[0].histogram, output[0].histogram + kSize);
  for (const float v : values)
    if (!std::isfinite(v))
      throw InputError(getClassName() + ": pcl::VFHEstimation gave a non-finite value");
  return values;
}

}  // namespace pcl_grasp
