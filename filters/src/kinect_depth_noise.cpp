#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/filters/kinect_depth_noise.h>
#include <pcl_grasp/filters/virtual_scanner.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace pcl_grasp
{
KinectDepthNoise::KinectDepthNoise(const Parameters& parameters, std::uint32_t seed)
  : parameters_(parameters), engine_(seed)
{
  auto require = [](bool ok, const char* field, const char* rule, float value) {
    if (!ok) {
      std::ostringstream message;
      message << getClassName() << ": " << field << ' ' << rule << " (got " << value << ")";
      throw ParameterError(message.str());
    }
  };
  const Parameters& p = parameters;
  require(p.axial_scale >= 0.f && std::isfinite(p.axial_scale), "axial_scale",
          "must be a finite number >= 0", p.axial_scale);
  require(p.lateral_sigma_px >= 0.f && std::isfinite(p.lateral_sigma_px), "lateral_sigma_px",
          "must be a finite number >= 0", p.lateral_sigma_px);
  require(p.disparity_step_px >= 0.f && std::isfinite(p.disparity_step_px), "disparity_step_px",
          "must be a finite number >= 0", p.disparity_step_px);
  require(p.focal_px > 0.f && std::isfinite(p.focal_px), "focal_px",
          "must be a positive finite number", p.focal_px);
  require(p.baseline_m > 0.f && std::isfinite(p.baseline_m), "baseline_m",
          "must be a positive finite number", p.baseline_m);
}

double
KinectDepthNoise::gaussian()
{
  auto uniform_open01 = [this]() {
    return (static_cast<double>(engine_()) + 0.5) * (1.0 / 4294967296.0);
  };
  const double r = std::sqrt(-2.0 * std::log(uniform_open01()));
  return r * std::cos(2.0 * M_PI * uniform_open01());
}

Eigen::Vector3d
KinectDepthNoise::apply(const Eigen::Vector3d& camera_point)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Eigen::Vector3d point = camera_point;
  if (!(point.z() > 0.0))
    return Eigen::Vector3d::Constant(nan);
  if (parameters_.lateral_sigma_px > 0.f) {
    const double sigma = parameters_.lateral_sigma_px * point.z() / parameters_.focal_px;
    point.x() += sigma * gaussian();
    point.y() += sigma * gaussian();
  }
  double z = point.z();
  if (parameters_.axial_scale > 0.f)
    z += parameters_.axial_scale * VirtualScanner::noiseSigma(static_cast<float>(z)) * gaussian();
  if (parameters_.disparity_step_px > 0.f && z > 0.0) {
    const double fb = static_cast<double>(parameters_.focal_px) * parameters_.baseline_m;
    const double step = parameters_.disparity_step_px;
    const double disparity = std::max(std::round(fb / z / step), 1.0) * step;
    z = fb / disparity;
  }
  if (!(z > 0.0))
    return Eigen::Vector3d::Constant(nan);
  return point * (z / point.z());
}

}  // namespace pcl_grasp
