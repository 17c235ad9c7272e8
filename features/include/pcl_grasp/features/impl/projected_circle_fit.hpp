#pragma once

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/features/projected_circle_fit.h>

#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <string>

namespace pcl_grasp
{
template <typename PointInT>
void
ProjectedCircleFit<PointInT>::setParameters(const Parameters& parameters)
{
  validateProjectedFitParameters(parameters.ends, parameters.c, this->getClassName());
  parameters_ = parameters;
}

template <typename PointInT>
ProjectedCircle
ProjectedCircleFit<PointInT>::fitCircle(const std::vector<Eigen::Vector2d>& points)
{
  if (points.size() < 3)
    throw InputError(std::string("ProjectedCircleFit::fitCircle: needs at least 3 points, got ") +
                     std::to_string(points.size()));
  // Centred and scaled to unit RMS radius, so that the fit behaves alike in mm and in m.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points)
    mean += p;
  mean /= static_cast<double>(points.size());
  double scale = 0.0;
  for (const auto& p : points)
    scale += (p - mean).squaredNorm();
  scale = std::sqrt(scale / static_cast<double>(points.size()));
  const auto n = static_cast<Eigen::Index>(points.size());
  Eigen::MatrixX2d q(n, 2);
  for (Eigen::Index i = 0; i < n; ++i)
    q.row(i) = ((points[static_cast<std::size_t>(i)] - mean) / scale).transpose();

  // Kasa: x^2 + y^2 + D x + E y + F = 0 in the least-squares sense; exact for points on a circle,
  // biased towards small circles for noisy arcs, which the geometric refinement removes.
  Eigen::MatrixXd a(n, 3);
  a << q, Eigen::VectorXd::Ones(n);
  const Eigen::VectorXd b = -q.rowwise().squaredNorm();
  const Eigen::Vector3d def = a.colPivHouseholderQr().solve(b);
  Eigen::Vector3d x(-0.5 * def(0), -0.5 * def(1), 0.0);
  const double r2 = x.head<2>().squaredNorm() - def(2);
  x(2) = r2 > 0.0 && std::isfinite(r2) ? std::sqrt(r2) : 1.0;
  if (!x.allFinite())
    x = Eigen::Vector3d(0.0, 0.0, 1.0);

  const auto residuals = [&q, n](const Eigen::Vector3d& c) {
    Eigen::VectorXd r(n);
    for (Eigen::Index i = 0; i < n; ++i)
      r(i) = (q.row(i).transpose() - c.head<2>()).norm() - c(2);
    return r;
  };
  // Levenberg-Marquardt on the radial residuals.
  Eigen::VectorXd r = residuals(x);
  double cost = r.squaredNorm();
  double lambda = 1e-3;
  for (int iteration = 0; iteration < 100; ++iteration) {
    Eigen::MatrixXd j(n, 3);
    for (Eigen::Index i = 0; i < n; ++i) {
      const Eigen::Vector2d d = q.row(i).transpose() - x.head<2>();
      const double length = d.norm();
      const Eigen::Vector2d u = length > 0.0 ? Eigen::Vector2d(d / length) : Eigen::Vector2d::Zero();
      j.row(i) << -u.x(), -u.y(), -1.0;
    }
    const Eigen::Matrix3d jtj = j.transpose() * j;
    const Eigen::Vector3d jtr = j.transpose() * r;
    bool improved = false;
    Eigen::Vector3d step = Eigen::Vector3d::Zero();
    for (int attempt = 0; attempt < 20 && !improved; ++attempt) {
      Eigen::Matrix3d damped = jtj;
      damped.diagonal() += lambda * (jtj.diagonal().array() + 1e-12).matrix();
      step = damped.ldlt().solve(-jtr);
      const Eigen::Vector3d candidate = x + step;
      const Eigen::VectorXd candidate_r = residuals(candidate);
      const double candidate_cost = candidate_r.squaredNorm();
      if (candidate.allFinite() && candidate_cost < cost) {
        x = candidate;
        r = candidate_r;
        cost = candidate_cost;
        lambda = std::max(lambda * 0.1, 1e-12);
        improved = true;
      }
      else {
        lambda *= 10.0;
      }
    }
    if (!improved || step.norm() < 1e-12 * (1.0 + x.norm()))
      break;
  }

  ProjectedCircle circle;
  circle.centre = mean + scale * x.head<2>();
  circle.radius = scale * std::abs(x(2));
  circle.relative_rmse = std::abs(x(2)) > 0.0
                           ? std::sqrt(cost / static_cast<double>(n)) / std::abs(x(2))
                           : std::numeric_limits<double>::infinity();
  return circle;
}

template <typename PointInT>
void
ProjectedCircleFit<PointInT>::computeFeature(PointCloudOut& output)
{
  const auto points =
    this->finitePoints(static_cast<std::size_t>(parameters_.ends.min_slice_points));
  computeFromEnds(points.size(),
                  extractProjectedEnds(points, parameters_.ends, this->getClassName()), output);
}

template <typename PointInT>
void
ProjectedCircleFit<PointInT>::computeFromEnds(std::size_t points_count,
                                              const std::array<ProjectedEnd, 2>& ends,
                                              PointCloudOut& output)
{
  this->requireFinitePoints(points_count,
                            static_cast<std::size_t>(parameters_.ends.min_slice_points));
  ends_ = ends;
  this->makeSinglePoint(output);
  for (std::size_t i = 0; i < 2; ++i) {
    if (ends_[i].collinear) {
      circles_[i] = ProjectedCircle();
      circles_[i].radius = std::numeric_limits<double>::infinity();
      circles_[i].relative_rmse = std::numeric_limits<double>::infinity();
      output[0].histogram[i] = 1.f;
      continue;
    }
    circles_[i] = fitCircle(ends_[i].outline);
    output[0].histogram[i] =
      static_cast<float>(fitErrorToFeature(circles_[i].relative_rmse, parameters_.c));
  }
}

}  // namespace pcl_grasp
