#pragma once

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/features/impl/order_statistics.hpp>
#include <pcl_grasp/features/taper_estimation.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace pcl_grasp
{
template <typename PointInT>
void
TaperEstimation<PointInT>::setParameters(const Parameters& parameters)
{
  const double fraction = parameters.initial_slice_fraction;
  if (!(fraction > 0.0 && fraction <= 0.5)) {
    std::ostringstream message;
    message << this->getClassName()
            << ": parameter initial_slice_fraction must be in (0, 0.5], got " << fraction;
    throw ParameterError(message.str());
  }
  if (parameters.min_points_per_slice < 1 || parameters.min_points_per_slice > kMaxPointsPerSlice) {
    std::ostringstream message;
    message << this->getClassName() << ": parameter min_points_per_slice must be in [1, "
            << kMaxPointsPerSlice << "], got " << parameters.min_points_per_slice;
    throw ParameterError(message.str());
  }
  parameters_ = parameters;
}

template <typename PointInT>
void
TaperEstimation<PointInT>::sliceAxis(const std::vector<Eigen::Vector3d>& points, int axis)
{
  const double low = minimum_[axis];
  const double high = maximum_[axis];
  const double extent = high - low;
  const double half = 0.5 * extent;
  const double step = parameters_.initial_slice_fraction * extent;
  const std::size_t m = parameters_.min_points_per_slice;
  const std::size_t n = points.size();

  double counted = std::numeric_limits<double>::quiet_NaN();  // the thickness last counted at
  const auto count = [&](double t) {
    counted = t;
    std::size_t lower = 0, upper = 0, either = 0;
    for (const auto& p : points) {
      const double c = p[axis];
      const bool in_lower = c <= low + t;
      const bool in_upper = c >= high - t;
      lower += in_lower;
      upper += in_upper;
      either += in_lower || in_upper;
    }
    lower_counts_[axis] = lower;
    upper_counts_[axis] = upper;
    end_counts_[axis] = either;
    return lower >= m && upper >= m;
  };

  double t = half;
  if (extent > 0.0) {
    // The thickness each slice needs is set by the m-th nearest point to its end; the slice grows
    // in whole steps, so take the first step past both.
    std::vector<double>& c = coordinates_scratch_;
    c.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      c[i] = points[i][axis];
    const double lower_need = order_statistics::orderPair(c, m - 1, tail_scratch_).first - low;
    const double upper_need = high - order_statistics::orderPair(c, n - m, tail_scratch_).first;
    const double need = std::max(lower_need, upper_need);
    double k = std::max(1.0, std::ceil(need / step));
    t = std::min(k * step, half);
    // low + k * step can round just below the m-th point: one more step then.
    for (int bump = 0; !count(t) && t < half && bump < 3; ++bump) {
      k += 1.0;
      t = std::min(k * step, half);
    }
  }
  if (!(counted == t))
    count(t);
  slice_thickness_[axis] = t;
}

template <typename PointInT>
void
TaperEstimation<PointInT>::computeFeature(PointCloudOut& output)
{
  computeFromPoints(this->finitePoints(2 * parameters_.min_points_per_slice), output);
}

template <typename PointInT>
void
TaperEstimation<PointInT>::computeFromPoints(const std::vector<Eigen::Vector3d>& points,
                                             PointCloudOut& output)
{
  this->requireFinitePoints(points.size(), 2 * parameters_.min_points_per_slice);

  minimum_ = points.front();
  maximum_ = points.front();
  for (const auto& p : points) {
    minimum_ = minimum_.cwiseMin(p);
    maximum_ = maximum_.cwiseMax(p);
  }
  if (!((maximum_ - minimum_).maxCoeff() > 0.0))
    throw InputError(this->getClassName() + ": degenerate: all points identical");

  this->makeSinglePoint(output);
  const double n = static_cast<double>(points.size());
  for (int axis = 0; axis < 3; ++axis) {
    sliceAxis(points, axis);
    const double lower = static_cast<double>(lower_counts_[axis]);
    const double upper = static_cast<double>(upper_counts_[axis]);
    // Both slices contain the extreme points, so lower + upper >= 2.
    output[0].histogram[axis] = static_cast<float>(lower / (lower + upper));
    output[0].histogram[3 + axis] =
        static_cast<float>(std::min(1.0, static_cast<double>(end_counts_[axis]) / n));
  }
}

}  // namespace pcl_grasp
