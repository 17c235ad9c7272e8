#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/core/thread_buffer.h>
#include <pcl_grasp/features/impl/convex_hull_2d.hpp>
#include <pcl_grasp/features/impl/order_statistics.hpp>
#include <pcl_grasp/features/projected_ends.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl_grasp
{
namespace
{
constexpr double kPi = 3.14159265358979323846;
/** Spread ratio below which a slice counts as collinear: well above float rounding of rotated
 * coordinates (about 1e-7), far below any real object's thickness. */
constexpr double kCollinearRatio = 1e-5;
/** Fewest outline points worth fitting a circle (3 unknowns) or a rectangle (5) to. */
constexpr std::size_t kMinOutlinePoints = 5;

/** Strict order of points farther from a centre, ties by coordinates, so that the choice does not
 * depend on the order of the input. */
bool
fartherThan(double d_a, const Eigen::Vector2d& a, double d_b, const Eigen::Vector2d& b)
{
  if (d_a != d_b)
    return d_a > d_b;
  return a.x() != b.x() ? a.x() < b.x() : a.y() < b.y();
}

/** Whether a point inside a convex polygon is within tolerance of its boundary: of some edge.
 * The edges are tried from cursor on (left at the edge found), as consecutive queries go round
 * the polygon; the answer does not depend on where the search starts. */
bool
nearBoundary(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& hull, double tolerance,
             std::size_t& cursor)
{
  const std::size_t n = hull.size();
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = (cursor + k) % n;
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d& b = hull[(i + 1) % n];
    const Eigen::Vector2d ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
    if ((p - (a + t * ab)).norm() <= tolerance) {
      cursor = i;
      return true;
    }
  }
  return false;
}

ProjectedEnd
projectSlice(const std::vector<Eigen::Vector3d>& points, double z_end, double thickness,
             const EndSliceParameters& parameters, double object_size,
             const std::string& class_name, const char* which)
{
  const bool lower = std::string(which) == "lower";
  ProjectedEnd end;
  end.z_low = lower ? z_end : z_end - thickness;
  end.z_high = lower ? z_end + thickness : z_end;
  auto& slice = threadBuffer<std::vector<Eigen::Vector2d>, struct ProjectedSlice>();
  // Compared as distances from the end, exactly as the thickness was computed, so that the
  // min_slice_points-th point is never lost to rounding. Every point written, counted if in the
  // slice: no branch to mispredict.
  slice.resize(points.size());
  std::size_t count = 0;
  for (const auto& p : points) {
    slice[count] = p.head<2>();
    count += static_cast<std::size_t>((lower ? p.z() - z_end : z_end - p.z()) <= thickness);
  }
  slice.resize(count);
  end.slice_points = slice.size();

  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const auto& q : slice)
    centroid += q;
  centroid /= static_cast<double>(slice.size());
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  double max_distance = 0.0;
  // Each point's distance from the centroid, computed once for the loops below.
  auto& distances = threadBuffer<std::vector<double>, struct ProjectedSliceDistances>();
  distances.resize(slice.size());
  for (std::size_t i = 0; i < slice.size(); ++i) {
    const Eigen::Vector2d d = slice[i] - centroid;
    covariance += d * d.transpose();
    distances[i] = d.norm();
    max_distance = std::max(max_distance, distances[i]);
  }
  covariance /= static_cast<double>(slice.size());
  if (!(max_distance > 1e-9 * object_size))
    throw InputError(class_name + ": the " + which +
                     " end's points all project onto one XY point; no cross-section to fit");
  const Eigen::Vector2d spread =
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(covariance, Eigen::EigenvaluesOnly)
      .eigenvalues()
      .cwiseMax(0.0)
      .cwiseSqrt();
  end.collinear = spread(0) <= kCollinearRatio * spread(1);
  if (end.collinear) {
    end.outline = slice;
    return end;
  }

  // Sectors start at the farthest point's direction, so that the sampling turns with the object.
  std::size_t farthest = 0;
  for (std::size_t i = 1; i < slice.size(); ++i)
    if (fartherThan(distances[i], slice[i], distances[farthest], slice[farthest]))
      farthest = i;
  const Eigen::Vector2d start = slice[farthest] - centroid;
  const double start_angle = std::atan2(start.y(), start.x());
  const auto sectors = static_cast<std::size_t>(parameters.outline_sectors);
  const double sector_width = 2.0 * kPi / static_cast<double>(sectors);
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> chosen(sectors, kNone);
  std::vector<double> chosen_distance(sectors, 0.0);
  for (std::size_t i = 0; i < slice.size(); ++i) {
    const Eigen::Vector2d d = slice[i] - centroid;
    const double distance = distances[i];
    if (distance == 0.0)
      continue;
    double angle = std::atan2(d.y(), d.x()) - start_angle + 0.5 * sector_width;
    angle -= 2.0 * kPi * std::floor(angle / (2.0 * kPi));
    const auto sector = std::min(sectors - 1, static_cast<std::size_t>(angle / sector_width));
    if (chosen[sector] == kNone ||
        fartherThan(distance, slice[i], chosen_distance[sector], slice[chosen[sector]])) {
      chosen[sector] = i;
      chosen_distance[sector] = distance;
    }
  }
  // A sector that holds no point of the outline (a sparse wall) would otherwise offer an inner
  // point of the cap; only points on the convex hull's boundary are kept, which a partial view's
  // arc (convex) passes whole.
  const auto hull = convex_hull_2d::convexHull2D(slice);
  const double tolerance = parameters.outline_tolerance * max_distance;
  std::size_t cursor = 0;
  for (const auto index : chosen)
    if (index != kNone && nearBoundary(slice[index], hull, tolerance, cursor))
      end.outline.push_back(slice[index]);
  if (end.outline.size() < kMinOutlinePoints)
    end.outline = slice;
  return end;
}

}  // namespace

void
validateEndSliceParameters(const EndSliceParameters& parameters, const std::string& class_name)
{
  const auto& p = parameters;
  if (!(p.max_slice_fraction > 0.0 && p.max_slice_fraction <= 1.0))
    throw ParameterError(class_name + ": max_slice_fraction must be in (0, 1], got " +
                         std::to_string(p.max_slice_fraction));
  if (!(p.slice_fraction > 0.0 && p.slice_fraction <= p.max_slice_fraction))
    throw ParameterError(class_name + ": slice_fraction must be in (0, max_slice_fraction], got " +
                         std::to_string(p.slice_fraction));
  if (p.min_slice_points < 5)
    throw ParameterError(class_name + ": min_slice_points must be >= 5, got " +
                         std::to_string(p.min_slice_points));
  if (!(p.outline_tolerance >= 0.0 && p.outline_tolerance <= 1.0))
    throw ParameterError(class_name + ": outline_tolerance must be in [0, 1], got " +
                         std::to_string(p.outline_tolerance));
  if (p.outline_sectors < 8 || p.outline_sectors > 3600)
    throw ParameterError(class_name + ": outline_sectors must be in [8, 3600], got " +
                         std::to_string(p.outline_sectors));
}

void
validateProjectedFitParameters(const EndSliceParameters& ends, double c,
                               const std::string& class_name)
{
  validateEndSliceParameters(ends, class_name);
  if (!(std::isfinite(c) && c > 0.0))
    throw ParameterError(class_name + ": c must be finite and > 0, got " + std::to_string(c));
}

std::array<ProjectedEnd, 2>
extractProjectedEnds(const std::vector<Eigen::Vector3d>& points,
                     const EndSliceParameters& parameters, const std::string& class_name)
{
  const auto k = static_cast<std::size_t>(parameters.min_slice_points);
  if (points.size() < k)
    throw InputError(class_name + ": needs at least " + std::to_string(k) + " points, got " +
                     std::to_string(points.size()));
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  // Kept between calls, as the estimators keep theirs: allocating these afresh each time faulted
  // their pages in afresh.
  auto& z = threadBuffer<std::vector<double>, struct ProjectedEndsZ>();
  auto& scratch = threadBuffer<std::vector<double>, struct ProjectedEndsScratch>();
  z.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d& p = points[i];
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
    z[i] = p.z();
  }
  const double object_size = (hi - lo).norm();
  if (!(object_size > 0.0))
    throw InputError(class_name + ": all points are identical");
  // Only the k-th lowest and highest z are needed: two selections, not a sort.
  scratch.reserve(z.size());
  const double z_low_k = order_statistics::orderPair(z, k - 1, scratch).first;
  const double z_high_k = order_statistics::orderPair(z, z.size() - k, scratch).first;
  const double height = hi.z() - lo.z();
  const double t_low = std::max(parameters.slice_fraction * height, z_low_k - lo.z());
  const double t_high = std::max(parameters.slice_fraction * height, hi.z() - z_high_k);
  const double t_max = parameters.max_slice_fraction * height;
  if (t_low > t_max || t_high > t_max)
    throw InputError(class_name + ": fewer than " + std::to_string(k) + " points in the " +
                     (t_low > t_max ? "lower" : "upper") + " end within max_slice_fraction (" +
                     std::to_string(parameters.max_slice_fraction) + ") of the height");
  return {projectSlice(points, lo.z(), t_low, parameters, object_size, class_name, "lower"),
          projectSlice(points, hi.z(), t_high, parameters, object_size, class_name, "upper")};
}

double
fitErrorToFeature(double relative_rmse, double c)
{
  if (!std::isfinite(relative_rmse))
    return 1.0;
  return std::clamp(std::tanh(0.5 * c * relative_rmse), 0.0, 1.0);
}

}  // namespace pcl_grasp
