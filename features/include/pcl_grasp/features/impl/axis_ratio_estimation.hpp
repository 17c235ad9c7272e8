#pragma once

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/features/axis_ratio_estimation.h>
#include <pcl_grasp/features/impl/order_statistics.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <sstream>
#include <string>
#include <utility>

namespace pcl_grasp
{
template <typename PointInT>
void
AxisRatioEstimation<PointInT>::setParameters(const Parameters& parameters)
{
  const double trim = parameters.extent_trim_fraction;
  if (!(trim >= 0.0 && trim < 0.25)) {
    std::ostringstream message;
    message << this->getClassName() << ": parameter extent_trim_fraction must be in [0, 0.25), got "
            << trim;
    throw ParameterError(message.str());
  }
  parameters_ = parameters;
}

template <typename PointInT>
Eigen::Matrix3d
AxisRatioEstimation<PointInT>::candidateAxes(const std::vector<Eigen::Vector3d>& points) const
{
  if (!parameters_.use_principal_axes)
    return Eigen::Matrix3d::Identity();
  // The six distinct sums only: d_i d_j and d_j d_i are the same product, so the mirrored
  // entries are those d * d^T would have added.
  double xx = 0.0, xy = 0.0, xz = 0.0, yy = 0.0, yz = 0.0, zz = 0.0;
  for (const auto& p : points) {
    const Eigen::Vector3d d = p - centroid_;
    xx += d.x() * d.x();
    xy += d.x() * d.y();
    xz += d.x() * d.z();
    yy += d.y() * d.y();
    yz += d.y() * d.z();
    zz += d.z() * d.z();
  }
  Eigen::Matrix3d covariance;
  covariance << xx, xy, xz, xy, yy, yz, xz, yz, zz;
  covariance /= static_cast<double>(points.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  return solver.eigenvectors();
}

template <typename PointInT>
double
AxisRatioEstimation<PointInT>::robustExtent(std::vector<double>& values) const
{
  // Linearly interpolated quantile (type 7, as numpy's default) at fraction f.
  const auto quantile = [&](double f) {
    const double position = f * static_cast<double>(values.size() - 1);
    const auto k = static_cast<std::size_t>(std::floor(position));
    const auto [below, above] = order_statistics::orderPair(values, k, tail_scratch_);
    if (k + 1 >= values.size())
      return below;
    return below + (position - static_cast<double>(k)) * (above - below);
  };
  const double trim = parameters_.extent_trim_fraction;
  const double low = quantile(trim);
  const double high = quantile(1.0 - trim);
  return std::max(0.0, high - low);
}

template <typename PointInT>
double
AxisRatioEstimation<PointInT>::robustExtent(const std::vector<Eigen::Vector3d>& points,
                                            const Eigen::Vector3d& axis,
                                            std::vector<double>& scratch) const
{
  scratch.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    scratch[i] = axis.dot(points[i] - centroid_);
  return robustExtent(scratch);
}

namespace axis_ratio_detail
{
/** reach[i] = |a_i| turn_a + |b_i| turn_b and shifted[i] = a_i + reach[i] for n points; returns the
 * largest |a_i| + |b_i|. Not inlined, so that the running maximum stays in a register: inlined
 * into the search, GCC 12 kept it in memory, a store and a load on every point's path. */
__attribute__((noinline)) inline double
reachOf(const double* a, const double* b, std::size_t n, double turn_a, double turn_b,
        double* reach, double* shifted)
{
  double scale = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double abs_a = std::abs(a[i]), abs_b = std::abs(b[i]);
    const double r = abs_a * turn_a + abs_b * turn_b;
    reach[i] = r;
    shifted[i] = a[i] + r;
    const double size = abs_a + abs_b;
    if (size > scale)
      scale = size;
  }
  return scale;
}
}  // namespace axis_ratio_detail

template <typename PointInT>
void
AxisRatioEstimation<PointInT>::refineAxes(const std::vector<Eigen::Vector3d>& points,
                                          Eigen::Matrix3d& axes) const
{
  const std::size_t n = points.size();
  constexpr double kDegree = M_PI / 180.0;
  // Total angle the pattern search below can reach: 2 + 1 + ... + 1/8 degrees.
  constexpr double kReach = 4.0 * kDegree;
  const double trim = parameters_.extent_trim_fraction;
  const double position_low = trim * static_cast<double>(n - 1);
  const double position_high = (1.0 - trim) * static_cast<double>(n - 1);
  const auto rank_low = static_cast<std::size_t>(std::floor(position_low));
  const auto rank_high = static_cast<std::size_t>(std::floor(position_high));

  // Turning by at most kReach moves point i's coordinate w = a cos + b sin by at most
  // d_i = |a_i| (1 - cos kReach) + |b_i| sin kReach. At every angle searched the (rank_low + 1)-th
  // smallest w is then at most that of a + d, so only points with a - d below it can be in the
  // low tail, and likewise for the high one: the quantiles of the tails alone are those of all
  // points, at a fraction of the cost. The slack covers the rounding of w.
  struct Tails
  {
    std::vector<std::size_t> low, high;
    double step = 0.0;  // first margin around the last order statistics
  };
  // The last order statistics of one tail: the pattern search turns by small angles, so the
  // next ones are near them, and only the values near them need selecting from.
  struct Last
  {
    bool valid = false;
    double below = 0.0, above = 0.0;
  };
  std::vector<double>& values = values_scratch_;
  std::vector<double>& reach = reach_scratch_;
  std::vector<double>& shifted = shifted_scratch_;
  reach.resize(n);
  shifted.resize(n);
  const double turn_a = 1.0 - std::cos(kReach), turn_b = std::sin(kReach);
  const auto tailsOf = [&](const std::vector<double>& a, const std::vector<double>& b,
                           Tails& tails) {
    const double scale =
        axis_ratio_detail::reachOf(a.data(), b.data(), n, turn_a, turn_b, reach.data(),
                                   shifted.data());
    const double slack = 1e-9 * scale;
    const double low_limit =
        order_statistics::orderPair(shifted, rank_low + 1, tail_scratch_).first + slack;
    for (std::size_t i = 0; i < n; ++i)
      shifted[i] = a[i] - reach[i];
    const double high_limit =
        order_statistics::orderPair(shifted, rank_high, tail_scratch_).first - slack;
    tails.low.clear();
    tails.high.clear();
    for (std::size_t i = 0; i < n; ++i) {
      if (a[i] - reach[i] <= low_limit)
        tails.low.push_back(i);
      if (a[i] + reach[i] >= high_limit)
        tails.high.push_back(i);
    }
    tails.step = 1e-3 * scale;
  };
  // The rank-th and next order statistics of the tail, interpolated at the position's fraction.
  const auto quantile = [&](std::size_t rank, double position, const Tails& tails, bool low_tail,
                            Last& last) {
    const auto pair =
        last.valid ? order_statistics::orderPairNear(values, rank, low_tail,
                                                     low_tail ? last.above : last.below,
                                                     tails.step, tail_scratch_)
                   : order_statistics::orderPair(values, rank, tail_scratch_);
    last = {true, pair.first, pair.second};
    const auto [below, above] = pair;
    if (rank + 1 >= values.size())
      return below;
    return below + (position - std::floor(position)) * (above - below);
  };
  const auto extentAt = [&](const std::vector<double>& a, const std::vector<double>& b,
                            const Tails& tails, double c, double s, Last& last_low,
                            Last& last_high) {
    values.clear();
    for (const auto i : tails.low)
      values.push_back(c * a[i] + s * b[i]);
    const double low = quantile(rank_low, position_low, tails, true, last_low);
    values.clear();
    for (const auto i : tails.high)
      values.push_back(c * a[i] + s * b[i]);
    const double high =
        quantile(rank_high - (n - tails.high.size()), position_high, tails, false, last_high);
    return std::max(0.0, high - low);
  };

  std::vector<double>& along_u = along_u_scratch_;
  std::vector<double>& along_v = along_v_scratch_;
  along_u.resize(n);
  along_v.resize(n);
  Tails tails_u, tails_v;
  for (const auto& [u, v] : {std::pair<int, int>{0, 1}, {0, 2}, {1, 2}}) {
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3d d = points[i] - centroid_;
      along_u[i] = axes.col(u).dot(d);
      along_v[i] = axes.col(v).dot(d);
    }
    tailsOf(along_u, along_v, tails_u);
    tailsOf(along_v, along_u, tails_v);
    Last last[4];
    const auto area = [&](double angle) {
      const double c = std::cos(angle), s = std::sin(angle);
      return extentAt(along_u, along_v, tails_u, c, s, last[0], last[1]) *
             extentAt(along_v, along_u, tails_v, c, -s, last[2], last[3]);
    };
    double angle = 0.0;
    double best = area(angle);
    for (double step = 2.0 * kDegree; step > 0.1 * kDegree; step *= 0.5) {
      for (const double candidate : {angle - step, angle + step}) {
        const double value = area(candidate);
        // A relative margin, so that rounding differences (another point order) never decide.
        if (value < best * (1.0 - 1e-9)) {
          best = value;
          angle = candidate;
          break;
        }
      }
    }
    const double c = std::cos(angle), s = std::sin(angle);
    const Eigen::Vector3d turned_u = c * axes.col(u) + s * axes.col(v);
    const Eigen::Vector3d turned_v = c * axes.col(v) - s * axes.col(u);
    axes.col(u) = turned_u;
    axes.col(v) = turned_v;
  }
}

template <typename PointInT>
void
AxisRatioEstimation<PointInT>::computeFeature(PointCloudOut& output)
{
  computeFromPoints(this->finitePoints(kMinPoints), output);
}

template <typename PointInT>
void
AxisRatioEstimation<PointInT>::computeFromPoints(const std::vector<Eigen::Vector3d>& points,
                                                 PointCloudOut& output)
{
  this->requireFinitePoints(points.size(), kMinPoints);

  double spread = 0.0;
  for (const auto& p : points)
    spread = std::max(spread, (p - points.front()).cwiseAbs().maxCoeff());
  if (!(spread > 0.0))
    throw InputError(this->getClassName() + ": degenerate: all points identical");

  centroid_ = Eigen::Vector3d::Zero();
  for (const auto& p : points)
    centroid_ += p;
  centroid_ /= static_cast<double>(points.size());

  Eigen::Matrix3d candidates = candidateAxes(points);
  if (parameters_.use_principal_axes && parameters_.refine_axes)
    refineAxes(points, candidates);
  std::array<double, 3> lengths{};
  for (int i = 0; i < 3; ++i)
    lengths[i] = robustExtent(points, candidates.col(i), values_scratch_);

  std::array<int, 3> order{0, 1, 2};
  std::stable_sort(order.begin(), order.end(),
                   [&lengths](int a, int b) { return lengths[a] > lengths[b]; });
  for (int i = 0; i < 3; ++i) {
    axis_lengths_[i] = lengths[order[i]];
    axes_.col(i) = candidates.col(order[i]);
  }
  // Eigenvector signs are arbitrary: make each axis's largest component positive, then the minor
  // axis the cross product so that the frame is right-handed (its sign changes no extent).
  for (int i = 0; i < 2; ++i) {
    Eigen::Index largest = 0;
    axes_.col(i).cwiseAbs().maxCoeff(&largest);
    if (axes_(largest, i) < 0.0)
      axes_.col(i) = -axes_.col(i);
  }
  axes_.col(2) = axes_.col(0).cross(axes_.col(1)).normalized();

  const double major = axis_lengths_[0];
  if (!(major > 0.0))
    throw InputError(this->getClassName() +
                     ": degenerate: all points but the trimmed ends identical (axis length 0)");
  // Relative tolerance well above float rounding of coordinates (about 1e-7 of the extent) so that
  // points on a line or plane stored as float still count as such.
  const double tolerance = 1e-5 * major;
  if (axis_lengths_[1] <= tolerance)
    throw InputError(this->getClassName() + ": degenerate: all points on a line");
  if (axis_lengths_[2] <= tolerance)
    axis_lengths_[2] = 0.0;

  this->makeSinglePoint(output);
  const auto clamp01 = [](double v) { return static_cast<float>(std::clamp(v, 0.0, 1.0)); };
  output[0].histogram[0] = clamp01(axis_lengths_[2] / axis_lengths_[0]);
  output[0].histogram[1] = clamp01(axis_lengths_[1] / axis_lengths_[0]);
  output[0].histogram[2] = clamp01(axis_lengths_[2] / axis_lengths_[1]);
}

}  // namespace pcl_grasp
