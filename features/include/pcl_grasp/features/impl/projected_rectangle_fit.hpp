#pragma once

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/features/projected_rectangle_fit.h>

#include <Eigen/Eigenvalues>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace pcl_grasp
{
namespace detail
{
/** Direction in [0, pi) of the line along unit vector u. */
inline double
lineAngle(const Eigen::Vector2d& u)
{
  constexpr double kPi = 3.14159265358979323846;
  double angle = std::atan2(u.y(), u.x());
  if (angle < 0.0)
    angle += kPi;
  if (angle >= kPi)
    angle -= kPi;
  return angle;
}
}  // namespace detail

template <typename PointInT>
void
ProjectedRectangleFit<PointInT>::setParameters(const Parameters& parameters)
{
  validateProjectedFitParameters(parameters.ends, parameters.c, this->getClassName());
  parameters_ = parameters;
}

template <typename PointInT>
ProjectedRectangle
ProjectedRectangleFit<PointInT>::fitRectangle(const std::vector<Eigen::Vector2d>& points)
{
  if (points.size() < 3)
    throw InputError(std::string("ProjectedRectangleFit::fitRectangle: needs at least 3 points, got ") +
                     std::to_string(points.size()));
  // OpenCV works in float: centre and scale first so that mm and m give the same rectangle.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points)
    mean += p;
  mean /= static_cast<double>(points.size());
  double scale = 0.0;
  for (const auto& p : points)
    scale = std::max(scale, (p - mean).norm());
  if (!(scale > 0.0))
    scale = 1.0;
  std::vector<cv::Point2f> cv_points;
  cv_points.reserve(points.size());
  for (const auto& p : points) {
    const Eigen::Vector2d q = (p - mean) / scale;
    cv_points.emplace_back(static_cast<float>(q.x()), static_cast<float>(q.y()));
  }
  const cv::RotatedRect rect = cv::minAreaRect(cv_points);
  cv::Point2f corners[4];
  rect.points(corners);
  const Eigen::Vector2d c0(corners[0].x, corners[0].y);
  const Eigen::Vector2d e1 = Eigen::Vector2d(corners[1].x, corners[1].y) - c0;
  const Eigen::Vector2d e2 =
    Eigen::Vector2d(corners[2].x, corners[2].y) - Eigen::Vector2d(corners[1].x, corners[1].y);
  const bool first_longer = e1.norm() >= e2.norm();
  const Eigen::Vector2d long_side = first_longer ? e1 : e2;
  const Eigen::Vector2d u = long_side.normalized();
  const Eigen::Vector2d v(-u.y(), u.x());
  const Eigen::Vector2d centre(rect.center.x, rect.center.y);

  // Half sizes re-measured in double along the rectangle's axes, so that every point is inside.
  double half_u = 0.0, half_v = 0.0;
  for (const auto& p : points) {
    const Eigen::Vector2d d = (p - mean) / scale - centre;
    half_u = std::max(half_u, std::abs(d.dot(u)));
    half_v = std::max(half_v, std::abs(d.dot(v)));
  }
  double sum_squares = 0.0;
  for (const auto& p : points) {
    const Eigen::Vector2d d = (p - mean) / scale - centre;
    const double residual =
      std::min(half_u - std::abs(d.dot(u)), half_v - std::abs(d.dot(v)));
    sum_squares += residual * residual;
  }
  ProjectedRectangle rectangle;
  rectangle.centre = mean + scale * centre;
  rectangle.size = Eigen::Vector2d(2.0 * half_u, 2.0 * half_v) * scale;
  if (rectangle.size.y() > rectangle.size.x()) {
    std::swap(rectangle.size.x(), rectangle.size.y());
    rectangle.angle_rad = detail::lineAngle(v);
  }
  else {
    rectangle.angle_rad = detail::lineAngle(u);
  }
  const double half_diagonal = std::hypot(half_u, half_v);
  rectangle.relative_rmse = half_diagonal > 0.0
                              ? std::sqrt(sum_squares / static_cast<double>(points.size())) /
                                  half_diagonal
                              : 0.0;
  return rectangle;
}

template <typename PointInT>
ProjectedRectangle
ProjectedRectangleFit<PointInT>::segmentRectangle(const std::vector<Eigen::Vector2d>& points)
{
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points)
    mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  for (const auto& p : points)
    covariance += (p - mean) * (p - mean).transpose();
  const Eigen::Vector2d u =
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(covariance).eigenvectors().col(1);
  double lo = 0.0, hi = 0.0;
  for (const auto& p : points) {
    const double t = (p - mean).dot(u);
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  ProjectedRectangle rectangle;
  rectangle.centre = mean + 0.5 * (lo + hi) * u;
  rectangle.size = Eigen::Vector2d(hi - lo, 0.0);
  rectangle.angle_rad = detail::lineAngle(u);
  rectangle.relative_rmse = 0.0;
  return rectangle;
}

template <typename PointInT>
void
ProjectedRectangleFit<PointInT>::computeFeature(PointCloudOut& output)
{
  const auto points =
    this->finitePoints(static_cast<std::size_t>(parameters_.ends.min_slice_points));
  computeFromEnds(points.size(),
                  extractProjectedEnds(points, parameters_.ends, this->getClassName()), output);
}

template <typename PointInT>
void
ProjectedRectangleFit<PointInT>::computeFromEnds(std::size_t points_count,
                                                 const std::array<ProjectedEnd, 2>& ends,
                                                 PointCloudOut& output)
{
  this->requireFinitePoints(points_count,
                            static_cast<std::size_t>(parameters_.ends.min_slice_points));
  ends_ = ends;
  this->makeSinglePoint(output);
  for (std::size_t i = 0; i < 2; ++i) {
    rectangles_[i] = ends_[i].collinear ? segmentRectangle(ends_[i].outline)
                                        : fitRectangle(ends_[i].outline);
    output[0].histogram[i] =
      static_cast<float>(fitErrorToFeature(rectangles_[i].relative_rmse, parameters_.c));
  }
}

}  // namespace pcl_grasp
