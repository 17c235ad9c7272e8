#pragma once

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/features/radial_profile_estimation.h>

#include <Eigen/Cholesky>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

namespace pcl_grasp
{
namespace radial_profile_detail
{
/** Linearly interpolated quantile (type 7) of values at fraction f; reorders values. */
inline double
quantile(std::vector<double>& values, double f)
{
  const double position = f * static_cast<double>(values.size() - 1);
  const auto k = static_cast<std::size_t>(std::floor(position));
  std::nth_element(values.begin(), values.begin() + k, values.end());
  const double below = values[k];
  if (k + 1 >= values.size())
    return below;
  const double above = *std::min_element(values.begin() + k + 1, values.end());
  return below + (position - static_cast<double>(k)) * (above - below);
}

inline double
median(std::vector<double>& values)
{
  return quantile(values, 0.5);
}

}  // namespace radial_profile_detail

template <typename PointInT>
void
RadialProfileEstimation<PointInT>::setParameters(const Parameters& parameters)
{
  std::ostringstream message;
  message << this->getClassName() << ": parameter ";
  if (!(parameters.trim_fraction >= 0.0 && parameters.trim_fraction < 0.25))
    message << "trim_fraction must be in [0, 0.25), got " << parameters.trim_fraction;
  else if (parameters.min_slice_points < 1)
    message << "min_slice_points must be at least 1";
  else if (!(parameters.max_ratio > 0.0) || !std::isfinite(parameters.max_ratio))
    message << "max_ratio must be finite and > 0, got " << parameters.max_ratio;
  else {
    parameters_ = parameters;
    return;
  }
  throw ParameterError(message.str());
}

template <typename PointInT>
void
RadialProfileEstimation<PointInT>::computeFeature(PointCloudOut& output)
{
  namespace detail = radial_profile_detail;
  const std::vector<Eigen::Vector3d> points = this->finitePoints(kMinPoints);
  const std::size_t n = points.size();
  const double max_ratio = parameters_.max_ratio;
  const double trim = parameters_.trim_fraction;

  std::vector<double> xs(n), ys(n), zs(n);
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    xs[i] = points[i].x();
    ys[i] = points[i].y();
    zs[i] = points[i].z();
    mean += points[i].head<2>();
  }
  mean /= static_cast<double>(n);
  const double z_low = detail::quantile(zs, trim), z_high = detail::quantile(zs, 1.0 - trim);
  if (!(z_high > z_low))
    throw InputError(this->getClassName() + ": the points have no height");
  const double half_extent =
      0.5 * std::max(detail::quantile(xs, 1.0 - trim) - detail::quantile(xs, trim),
                     detail::quantile(ys, 1.0 - trim) - detail::quantile(ys, trim));

  // Kasa's fit, about the mean for conditioning: u^2 + v^2 + a u + b v + c = 0 in least squares.
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (const auto& p : points) {
    const Eigen::Vector2d d = p.head<2>() - mean;
    const Eigen::Vector3d row(d.x(), d.y(), 1.0);
    normal += row * row.transpose();
    rhs -= row * d.squaredNorm();
  }
  // Collinear points (x, y) fit no circle: the spread across their line is about zero.
  const Eigen::Matrix2d spread = normal.topLeftCorner<2, 2>();
  const double spread_trace = spread.trace(), spread_det = spread.determinant();
  const double least_spread =
      0.5 * (spread_trace - std::sqrt(std::max(0.0, spread_trace * spread_trace - 4.0 * spread_det)));
  const bool collinear = !(least_spread > 1e-10 * spread_trace);
  const Eigen::LDLT<Eigen::Matrix3d> solver(normal);
  const Eigen::Vector3d abc = solver.solve(rhs);
  const Eigen::Vector2d offset(-0.5 * abc.x(), -0.5 * abc.y());
  const double radius_squared = offset.squaredNorm() - abc.z();
  const bool circle = !collinear && solver.info() == Eigen::Success && abc.allFinite() && radius_squared > 0.0 &&
                      half_extent > 0.0 &&
                      std::sqrt(radius_squared) < max_ratio * half_extent;

  this->makeSinglePoint(output);
  auto& values = output[0].histogram;
  std::fill(std::begin(values), std::end(values), 0.f);
  if (!circle) {
    centre_ = mean;
    radius_ = std::numeric_limits<double>::infinity();
    values[0] = static_cast<float>(max_ratio);
    return;
  }
  centre_ = mean + offset;
  radius_ = std::sqrt(radius_squared);
  values[0] = static_cast<float>(radius_ / half_extent);

  std::array<std::vector<double>, kSlices> distances;
  const double slice_height = (z_high - z_low) / static_cast<double>(kSlices);
  for (const auto& p : points) {
    const double s = std::floor((p.z() - z_low) / slice_height);
    const auto slice = static_cast<std::size_t>(std::clamp(s, 0.0, double(kSlices - 1)));
    distances[slice].push_back((p.head<2>() - centre_).norm());
  }
  for (std::size_t k = 0; k < kSlices; ++k) {
    auto& d = distances[k];
    if (d.size() < parameters_.min_slice_points)
      continue;
    const double middle = detail::median(d);
    double deviation = 0.0;
    for (const double v : d)
      deviation += std::abs(v - middle);
    deviation /= static_cast<double>(d.size());
    values[1 + k] = static_cast<float>(std::min(middle / radius_, max_ratio));
    values[1 + kSlices + k] = static_cast<float>(std::min(deviation / radius_, max_ratio));
  }
}

}  // namespace pcl_grasp
