#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/filters/hidden_point_removal.h>
#include <pcl_grasp/filters/hidden_point_removal_scanner.h>
#include <pcl_grasp/filters/mesh_sampler.h>

#include <cmath>
#include <sstream>
#include <string>

namespace pcl_grasp
{
namespace
{
std::string
formatValue(double value)
{
  std::ostringstream ss;
  ss << value;
  return ss.str();
}
}  // namespace

void
HiddenPointRemovalScanner::validateParameters() const
{
  const std::string who = getClassName();
  const Parameters& p = parameters_;
  if (!p.eye.allFinite() || !p.target.allFinite() || !p.up.allFinite())
    throw ParameterError(who + ": eye, target and up must be finite");
  const Eigen::Vector3d view = (p.target - p.eye).cast<double>();
  if (!(view.norm() > 0.0))
    throw ParameterError(who + ": eye and target must differ");
  const Eigen::Vector3d up = p.up.cast<double>();
  if (!(up.norm() > 0.0) || view.normalized().cross(up.normalized()).norm() < 1e-6)
    throw ParameterError(who + ": up must be non-zero and not parallel to target - eye");
  if (!(p.min_depth_m >= 0.f) || !std::isfinite(p.min_depth_m))
    throw ParameterError(who + ": min_depth_m must be a finite number >= 0 (got " +
                         formatValue(p.min_depth_m) + ")");
  if (!(p.min_depth_m < p.max_depth_m) || !std::isfinite(p.max_depth_m))
    throw ParameterError(who + ": max_depth_m must be finite and > min_depth_m (got " +
                         formatValue(p.max_depth_m) + ")");
  if (p.sample_points < 4 || p.sample_points > MeshSampler::kMaxPoints)
    throw ParameterError(who + ": sample_points must be in [4, " +
                         std::to_string(MeshSampler::kMaxPoints) + "] (got " +
                         std::to_string(p.sample_points) + ")");
  if (!(p.radius_factor > 1.0) || !std::isfinite(p.radius_factor))
    throw ParameterError(who + ": radius_factor must be a finite number > 1 (got " +
                         formatValue(p.radius_factor) + ")");
}

Eigen::Affine3d
HiddenPointRemovalScanner::getCameraPose() const
{
  validateParameters();
  const Eigen::Vector3d eye = parameters_.eye.cast<double>();
  const Eigen::Vector3d forward = (parameters_.target.cast<double>() - eye).normalized();
  const Eigen::Vector3d right = forward.cross(parameters_.up.cast<double>()).normalized();
  Eigen::Affine3d pose = Eigen::Affine3d::Identity();
  pose.linear().col(0) = right;
  pose.linear().col(1) = forward.cross(right);
  pose.linear().col(2) = forward;
  pose.translation() = eye;
  return pose;
}

void
HiddenPointRemovalScanner::scan(pcl::PointCloud<pcl::PointXYZ>& output)
{
  const std::string who = getClassName();
  if (!mesh_)
    throw InputError(who + ": no input mesh set");
  if (mesh_->empty())
    throw InputError(who + ": the mesh has no triangles");
  const Eigen::Affine3d camera_to_world = getCameraPose();
  // Built before the work so that a bad noise parameter fails first.
  KinectDepthNoise noise(parameters_.noise, parameters_.seed * 2654435761u + 1u);

  MeshSampler sampler;
  sampler.setInputMesh(mesh_);
  sampler.setParameters({parameters_.sample_points, parameters_.seed});
  pcl::PointCloud<pcl::PointXYZ>::Ptr sample(new pcl::PointCloud<pcl::PointXYZ>);
  sampler.sample(*sample);

  HiddenPointRemoval<pcl::PointXYZ> hpr;
  hpr.setParameters({parameters_.eye, parameters_.radius_factor});
  hpr.setInputCloud(sample);
  pcl::Indices visible;
  hpr.filter(visible);

  const Eigen::Affine3d world_to_camera = camera_to_world.inverse();
  output.clear();
  output.reserve(visible.size());
  for (const auto index : visible) {
    Eigen::Vector3d point = world_to_camera * (*sample)[index].getVector3fMap().cast<double>();
    if (point.z() < parameters_.min_depth_m || point.z() > parameters_.max_depth_m)
      continue;
    if (parameters_.add_noise) {
      point = noise.apply(point);
      if (!point.allFinite())
        continue;
    }
    pcl::PointXYZ out;
    out.getVector3fMap() = (camera_to_world * point).cast<float>();
    output.push_back(out);
  }
  output.width = static_cast<std::uint32_t>(output.size());
  output.height = 1;
  output.is_dense = true;
  output.sensor_origin_ = Eigen::Vector4f(parameters_.eye.x(), parameters_.eye.y(),
                                          parameters_.eye.z(), 0.f);
  output.sensor_orientation_ = Eigen::Quaternionf(camera_to_world.linear().cast<float>());
}

}  // namespace pcl_grasp
