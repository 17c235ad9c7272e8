#pragma once

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/core/thread_buffer.h>
#include <pcl_grasp/features/cylinder_handle_estimation.h>
#include <pcl_grasp/features/impl/convex_hull_2d.hpp>

#include <pcl/surface/convex_hull.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>
#include <utility>

namespace pcl_grasp
{
namespace cylinder_handle_detail
{
using convex_hull_2d::cross;

inline double
signedArea(const std::vector<Eigen::Vector2d>& polygon)
{
  double area = 0.0;
  for (std::size_t i = 0, n = polygon.size(); i < n; ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % n];
    area += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * area;
}

inline Eigen::Vector2d
areaCentroid(const std::vector<Eigen::Vector2d>& polygon)
{
  // Relative to the first vertex, for precision far from the origin.
  const Eigen::Vector2d origin = polygon.front();
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double area2 = 0.0;
  for (std::size_t i = 1; i + 1 < polygon.size(); ++i) {
    const Eigen::Vector2d a = polygon[i] - origin;
    const Eigen::Vector2d b = polygon[i + 1] - origin;
    const double w = a.x() * b.y() - b.x() * a.y();
    sum += w * (a + b) / 3.0;
    area2 += w;
  }
  return origin + sum / area2;
}

/** The convex polygon with the vertices dropped that lie within tolerance of the chord that
 * replaces them: a sampled round object's top view has thousands of vertices on its circle, which
 * would make every intersection in the symmetry search quadratic in them. */
inline std::vector<Eigen::Vector2d>
simplifyConvex(const std::vector<Eigen::Vector2d>& polygon, double tolerance)
{
  const std::size_t n = polygon.size();
  if (n <= 3)
    return polygon;
  const auto distance_to_segment = [](const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                      const Eigen::Vector2d& b) {
    const Eigen::Vector2d ab = b - a;
    const double length2 = ab.squaredNorm();
    const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
    return (p - (a + t * ab)).norm();
  };
  std::vector<Eigen::Vector2d> kept{polygon[0]};
  std::size_t last = 0;
  for (std::size_t i = 1; i < n; ++i) {
    const Eigen::Vector2d& next = polygon[(i + 1) % n];
    for (std::size_t j = last + 1; j <= i; ++j) {
      if (distance_to_segment(polygon[j], polygon[last], next) > tolerance) {
        kept.push_back(polygon[i]);
        last = i;
        break;
      }
    }
  }
  return kept.size() >= 3 ? kept : polygon;
}

/** std::hypot as glibc computes it on x86-64 (its kernel without FMA, glibc 2.35 and later), but
 * inline: the symmetry fit calls it about a hundred times per outline vertex. The same operations
 * in the same order give the same bits; the uncommon cases (huge, tiny or very unequal values)
 * go to std::hypot itself. */
inline double
hypot(double x, double y)
{
  double ax = std::abs(x), ay = std::abs(y);
  if (ax < ay)
    std::swap(ax, ay);
  if (!(ax <= 0x1p+511) || !(ay >= 0x1p-511) || ay <= ax * 0x1p-54)
    return std::hypot(x, y);
  const double h = std::sqrt(ax * ax + ay * ay);
  double t1, t2;
  if (h <= 2.0 * ay) {
    const double delta = h - ay;
    t1 = ax * (2.0 * delta - ax);
    t2 = (delta - 2.0 * (ax - ay)) * delta;
  }
  else {
    const double delta = h - ax;
    t1 = 2.0 * delta * (ax - 2.0 * ay);
    t2 = (4.0 * delta - ay) * ay + delta * delta;
  }
  return h - (t1 + t2) / (2.0 * h);
}

/** The sum over the points of (hypot(x, y - centre_y) - radius)^2, added in point order, with
 * hypot() as above: with SSE2 two points at a time (the same operations on each lane), as the
 * centre fit evaluates it about a hundred times.
 *
 * Once a partial sum is over bound the rest is skipped and that partial sum returned: the terms
 * are never negative, so the whole sum would be over bound too, and a caller that only compares
 * it with bound decides as it would on the whole sum. */
inline double
radialErrorSum(const std::vector<Eigen::Vector2d>& points, double centre_y, double radius,
               double bound = std::numeric_limits<double>::infinity())
{
  const std::size_t n = points.size();
  double sum = 0.0;
  std::size_t i = 0;
#if defined(__SSE2__)
  const __m128d sign = _mm_set1_pd(-0.0);
  const __m128d cy = _mm_set1_pd(centre_y);
  const __m128d r = _mm_set1_pd(radius);
  const __m128d large = _mm_set1_pd(0x1p+511), tiny = _mm_set1_pd(0x1p-511);
  const __m128d eps = _mm_set1_pd(0x1p-54), four = _mm_set1_pd(4.0);
  for (; i + 2 <= n; i += 2) {
    const __m128d p0 = _mm_loadu_pd(points[i].data());
    const __m128d p1 = _mm_loadu_pd(points[i + 1].data());
    const __m128d x = _mm_andnot_pd(sign, _mm_unpacklo_pd(p0, p1));
    const __m128d y = _mm_andnot_pd(sign, _mm_sub_pd(_mm_unpackhi_pd(p0, p1), cy));
    const __m128d ax = _mm_max_pd(x, y), ay = _mm_min_pd(x, y);
    const __m128d uncommon = _mm_or_pd(
        _mm_or_pd(_mm_cmpnle_pd(ax, large), _mm_cmpnge_pd(ay, tiny)),
        _mm_cmple_pd(ay, _mm_mul_pd(ax, eps)));
    const __m128d h = _mm_sqrt_pd(_mm_add_pd(_mm_mul_pd(ax, ax), _mm_mul_pd(ay, ay)));
    const __m128d d1 = _mm_sub_pd(h, ay);
    const __m128d s1 = _mm_add_pd(
        _mm_mul_pd(ax, _mm_sub_pd(_mm_add_pd(d1, d1), ax)),
        _mm_mul_pd(_mm_sub_pd(d1, _mm_add_pd(_mm_sub_pd(ax, ay), _mm_sub_pd(ax, ay))), d1));
    const __m128d d2 = _mm_sub_pd(h, ax);
    const __m128d s2 = _mm_add_pd(
        _mm_mul_pd(_mm_add_pd(d2, d2), _mm_sub_pd(ax, _mm_add_pd(ay, ay))),
        _mm_add_pd(_mm_mul_pd(_mm_sub_pd(_mm_mul_pd(four, d2), ay), ay), _mm_mul_pd(d2, d2)));
    const __m128d first = _mm_cmple_pd(h, _mm_add_pd(ay, ay));
    const __m128d correction = _mm_or_pd(_mm_and_pd(first, s1), _mm_andnot_pd(first, s2));
    const __m128d e = _mm_sub_pd(_mm_sub_pd(h, _mm_div_pd(correction, _mm_add_pd(h, h))), r);
    double lane[2];
    _mm_storeu_pd(lane, e);
    const int lanes = _mm_movemask_pd(uncommon);
    if (lanes & 1)
      lane[0] = std::hypot(points[i].x(), points[i].y() - centre_y) - radius;
    if (lanes & 2)
      lane[1] = std::hypot(points[i + 1].x(), points[i + 1].y() - centre_y) - radius;
    sum += lane[0] * lane[0];
    sum += lane[1] * lane[1];
    if (sum > bound)
      return sum;
  }
#endif
  for (; i < n; ++i) {
    const double e = hypot(points[i].x(), points[i].y() - centre_y) - radius;
    sum += e * e;
    if (sum > bound)
      return sum;
  }
  return sum;
}

/** Minimises f on [a, b] by golden-section search. f(x, bound) is f at x, or, once f knows that
 * its value is over bound, any value over bound: each new value is only compared with the one
 * kept from before (the bound), and it is dropped when it is the larger. */
template <typename Function>
double
goldenSection(const Function& f, double a, double b, int iterations = 40)
{
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  constexpr double kNoBound = std::numeric_limits<double>::infinity();
  double c = b - ratio * (b - a);
  double d = a + ratio * (b - a);
  double fc = f(c, kNoBound);
  double fd = f(d, kNoBound);
  for (int i = 0; i < iterations; ++i) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - ratio * (b - a);
      fc = f(c, fd);
    }
    else {
      a = c;
      c = d;
      fc = fd;
      d = a + ratio * (b - a);
      fd = f(d, fc);
    }
  }
  return 0.5 * (a + b);
}

}  // namespace cylinder_handle_detail

template <typename PointInT>
void
CylinderHandleEstimation<PointInT>::setParameters(const Parameters& parameters)
{
  const auto fail = [this](const char* field, const std::string& range, double value) {
    std::ostringstream message;
    message << this->getClassName() << ": parameter " << field << " must be " << range << ", got "
            << value;
    throw ParameterError(message.str());
  };
  if (parameters.rotation_steps < 4 || parameters.rotation_steps > 100000)
    fail("rotation_steps", "in [4, 100000]", parameters.rotation_steps);
  if (!(parameters.shell_width_fraction >= 0.0 && parameters.shell_width_fraction <= 10.0))
    fail("shell_width_fraction", "in [0, 10]", parameters.shell_width_fraction);
  if (!(parameters.c > 0.0 && std::isfinite(parameters.c)))
    fail("c", "finite and > 0", parameters.c);
  if (parameters.refit_iterations < 0 || parameters.refit_iterations > 100)
    fail("refit_iterations", "in [0, 100]", parameters.refit_iterations);
  parameters_ = parameters;
}

template <typename PointInT>
std::vector<Eigen::Vector3d>
CylinderHandleEstimation<PointInT>::hullVertices(const std::vector<Eigen::Vector3d>& points) const
{
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points)
    mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const auto& p : points)
    covariance += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  const Eigen::Vector3d eigenvalues = solver.eigenvalues();
  // Coplanar or thinner: qhull would only fail (loudly), so use the points themselves.
  if (points.size() < 4 || !(eigenvalues(0) > 1e-10 * eigenvalues(2)))
    return points;

  // Centred, so that float coordinates keep their precision far from the origin.
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->reserve(points.size());
  for (const auto& p : points) {
    const Eigen::Vector3d d = p - mean;
    cloud->push_back(pcl::PointXYZ(static_cast<float>(d.x()), static_cast<float>(d.y()),
                                   static_cast<float>(d.z())));
  }
  pcl::ConvexHull<pcl::PointXYZ> hull;
  hull.setDimension(3);
  hull.setInputCloud(cloud);
  pcl::PointCloud<pcl::PointXYZ> vertices;
  hull.reconstruct(vertices);
  if (vertices.size() < 4)
    return points;
  std::vector<Eigen::Vector3d> result;
  result.reserve(vertices.size());
  for (const auto& v : vertices)
    result.push_back(mean + v.getVector3fMap().template cast<double>());
  return result;
}

template <typename PointInT>
std::vector<Eigen::Vector2d>
CylinderHandleEstimation<PointInT>::topViewPolygon(const std::vector<Eigen::Vector3d>& vertices) const
{
  // Kept between calls: allocating it afresh each time faulted its pages in afresh.
  auto& projected = threadBuffer<std::vector<Eigen::Vector2d>, struct TopViewProjection>();
  projected.resize(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i)
    projected[i] = vertices[i].head<2>();
  std::vector<Eigen::Vector2d> polygon = convex_hull_2d::convexHullOf(projected);
  double extent = 0.0;
  for (const auto& p : polygon)
    extent = std::max(extent, (p - polygon.front()).norm());
  if (polygon.size() < 3 ||
      !(cylinder_handle_detail::signedArea(polygon) > 1e-8 * extent * extent))
    throw InputError(this->getClassName() +
                     ": the top view of the points has no area (all points identical, or on one "
                     "vertical line or plane)");
  return polygon;
}

template <typename PointInT>
double
CylinderHandleEstimation<PointInT>::mirrorLineAngle(const std::vector<Eigen::Vector2d>& polygon,
                                                   const Eigen::Vector2d& centroid,
                                                   double& asymmetry)
{
  const double area = cylinder_handle_detail::signedArea(polygon);
  std::vector<Eigen::Vector2d>& mirrored = mirrored_;
  mirrored.resize(polygon.size());
  const auto asymmetry_at = [&](double angle) {
    const Eigen::Vector2d u(std::cos(angle), std::sin(angle));
    // Mirroring reverses the winding; fill backwards to keep it counter-clockwise.
    for (std::size_t i = 0, n = polygon.size(); i < n; ++i) {
      const Eigen::Vector2d d = polygon[i] - centroid;
      mirrored[n - 1 - i] = centroid + 2.0 * d.dot(u) * u - d;
    }
    convex_intersection::intersectConvex(polygon, mirrored, clipped_, clip_ring_);
    const double common = cylinder_handle_detail::signedArea(clipped_);
    return std::clamp(1.0 - common / area, 0.0, 1.0);
  };

  const int steps = parameters_.rotation_steps;
  const double step = M_PI / steps;
  std::vector<double> values(steps);
  for (int i = 0; i < steps; ++i)
    values[i] = asymmetry_at(i * step);
  const double best_value = *std::min_element(values.begin(), values.end());

  // Shapes with several mirror lines (a box, a cylinder) have several minima as good as the best;
  // of those take the line across which the top view is widest, so that the choice does not flip
  // with the sampling (a box gets the circle through its long sides).
  const auto width_across = [&](double angle) {
    const Eigen::Vector2d v(std::sin(angle), -std::cos(angle));
    double low = std::numeric_limits<double>::infinity(), high = -low;
    for (const auto& p : polygon) {
      low = std::min(low, p.dot(v));
      high = std::max(high, p.dot(v));
    }
    return high - low;
  };
  int best = 0;
  double best_width = -1.0;
  for (int i = 0; i < steps; ++i) {
    const double previous = values[(i + steps - 1) % steps];
    const double next = values[(i + 1) % steps];
    if (values[i] > previous || values[i] > next || values[i] > best_value + kTieTolerance)
      continue;
    const double width = width_across(i * step);
    // Widths equal to 0.1% (a cylinder's every line) keep the most symmetric candidate.
    if (width > best_width * (1.0 + 1e-3) ||
        (width >= best_width * (1.0 - 1e-3) && values[i] < values[best])) {
      best_width = std::max(width, best_width);
      best = i;
    }
  }
  double best_angle = cylinder_handle_detail::goldenSection(
      [&](double angle, double) { return asymmetry_at(angle); }, (best - 1) * step,
      (best + 1) * step, 30);
  asymmetry = asymmetry_at(best_angle);
  if (!(asymmetry <= values[best])) {
    best_angle = best * step;
    asymmetry = values[best];
  }
  best_angle = std::fmod(best_angle, M_PI);
  return best_angle < 0.0 ? best_angle + M_PI : best_angle;
}

template <typename PointInT>
double
CylinderHandleEstimation<PointInT>::fitCentreY(const std::vector<Eigen::Vector2d>& points,
                                               double radius, double y_min, double y_max,
                                               double guess)
{
  // Each sum is only compared with a bound: it may stop once it is over it.
  const auto rms = [&](double centre_y, double bound) {
    return cylinder_handle_detail::radialErrorSum(points, centre_y, radius, bound);
  };
  // A scan first: with the handle's points the error need not be unimodal over the whole range.
  constexpr int kScanSteps = 64;
  const double step = (y_max - y_min) / kScanSteps;
  // The first of the smallest values, as a scan in order finds it; the step nearest the guess is
  // taken first, so that its value bounds the sums of the others from the start.
  int best = 0;
  double best_value = std::numeric_limits<double>::infinity();
  const auto consider = [&](int i) {
    const double value = rms(y_min + i * step, best_value);
    if (value < best_value || (value == best_value && i < best)) {
      best_value = value;
      best = i;
    }
  };
  const double nearest = std::round((guess - y_min) / step);
  const int first = nearest >= 0.0 && nearest <= kScanSteps ? static_cast<int>(nearest) : 0;
  consider(first);
  for (int i = 0; i <= kScanSteps; ++i)
    if (i != first)
      consider(i);
  const double centre = y_min + best * step;
  const double refined = cylinder_handle_detail::goldenSection(rms, centre - step, centre + step);
  return rms(refined, best_value) <= best_value ? refined : centre;
}

template <typename PointInT>
void
CylinderHandleEstimation<PointInT>::computeFeature(PointCloudOut& output)
{
  result_.handle_indices.clear();
  std::vector<Eigen::Vector3d> points;
  pcl::Indices point_indices;
  points.reserve(this->indices_->size());
  point_indices.reserve(this->indices_->size());
  for (const auto index : *this->indices_) {
    const PointInT& p = (*this->input_)[index];
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) {
      points.emplace_back(p.x, p.y, p.z);
      point_indices.push_back(index);
    }
  }
  computeFromPoints(points, point_indices, output);
}

template <typename PointInT>
void
CylinderHandleEstimation<PointInT>::computeFromPoints(const std::vector<Eigen::Vector3d>& points,
                                                      const pcl::Indices& point_indices,
                                                      PointCloudOut& output)
{
  result_.handle_indices.clear();
  this->requireFinitePoints(points.size(), kMinPoints);

  // A new field must join the comparison below.
  static_assert(sizeof(void*) != 8 || sizeof(Parameters) == 32,
                "compare every field of Parameters in CylinderHandleEstimation's reuse");
  struct Last
  {
    bool valid = false;
    // Lent once, to another estimator: one that repeats its own fit, or a pipeline run again on
    // the same cloud (a benchmark loop), fits again, so that its time stays that of the fit.
    bool lent = false;
    const CylinderHandleEstimation* owner = nullptr;
    Parameters parameters;
    std::vector<Eigen::Vector3d> points;
    pcl::Indices point_indices;
    Result result;
  };
  static thread_local Last last;
  const Parameters& p = parameters_;
  const Parameters& q = last.parameters;
  const bool same = last.valid && !last.lent && last.owner != this && p.rotation_steps == q.rotation_steps &&
                    p.shell_width_fraction == q.shell_width_fraction && p.c == q.c &&
                    p.refit_iterations == q.refit_iterations &&
                    p.fit_on_3d_hull == q.fit_on_3d_hull && points.size() == last.points.size() &&
                    point_indices == last.point_indices &&
                    // Bitwise, so that even the sign of a zero is the same.
                    std::memcmp(points.data(), last.points.data(),
                                points.size() * sizeof(Eigen::Vector3d)) == 0;
  if (same) {
    result_ = last.result;
    last.lent = true;
  }
  else {
    last.valid = false;
    fit(points, point_indices);
    last.parameters = parameters_;
    last.points = points;
    last.point_indices = point_indices;
    last.result = result_;
    last.owner = this;
    last.lent = false;
    last.valid = true;
  }
  this->makeSinglePoint(output);
  output[0].histogram[0] = result_.value;
}

template <typename PointInT>
void
CylinderHandleEstimation<PointInT>::fit(const std::vector<Eigen::Vector3d>& points,
                                        const pcl::Indices& point_indices)
{
  // The top view of the 3D hull is the 2D hull of the top view; only the fit's points differ.
  const std::vector<Eigen::Vector3d> hull_3d =
      parameters_.fit_on_3d_hull ? hullVertices(points) : std::vector<Eigen::Vector3d>();
  const std::vector<Eigen::Vector2d> outline =
      topViewPolygon(parameters_.fit_on_3d_hull ? hull_3d : points);
  std::vector<Eigen::Vector2d> vertices;
  if (parameters_.fit_on_3d_hull) {
    vertices.reserve(hull_3d.size());
    for (const auto& p : hull_3d)
      vertices.push_back(p.head<2>());
  }
  else {
    vertices = outline;
  }
  double size = 0.0;
  for (const auto& p : outline)
    size = std::max(size, (p - outline.front()).norm());
  // 1e-3 of the size: the area lost (under 0.3%, alike on both sides) is below the tie tolerance.
  const std::vector<Eigen::Vector2d> polygon =
      cylinder_handle_detail::simplifyConvex(outline, 1e-3 * size);
  const Eigen::Vector2d centroid = cylinder_handle_detail::areaCentroid(polygon);
  const double line_angle = mirrorLineAngle(polygon, centroid, result_.asymmetry);

  // Top-view frame: the mirror line u is its Y axis, v = u turned by -90 degrees its X axis.
  const Eigen::Vector2d u(std::cos(line_angle), std::sin(line_angle));
  const Eigen::Vector2d v(u.y(), -u.x());
  std::vector<Eigen::Vector2d> rotated;
  rotated.reserve(vertices.size());
  double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min;
  double y_min = x_min, y_max = -x_min;
  for (const auto& p : vertices) {
    const Eigen::Vector2d d = p - centroid;
    rotated.emplace_back(d.dot(v), d.dot(u));
    x_min = std::min(x_min, rotated.back().x());
    x_max = std::max(x_max, rotated.back().x());
    y_min = std::min(y_min, rotated.back().y());
    y_max = std::max(y_max, rotated.back().y());
  }
  const double radius = 0.5 * (x_max - x_min);
  const double axis_x = 0.5 * (x_max + x_min);
  for (auto& p : rotated)
    p.x() -= axis_x;
  const double shell = parameters_.shell_width_fraction * radius;

  // The centroid is the origin: a round body's centre is near it.
  double centre_y = fitCentreY(rotated, radius, y_min, y_max, 0.0);
  std::vector<Eigen::Vector2d> inliers;
  // Which of the rotated points centre_y was fitted to (all, at first): a refit to the same
  // points would give the same centre, which ends the refits, so it is not run.
  std::vector<std::size_t> fitted, selected;
  bool fitted_all = true;
  for (int iteration = 0; iteration < parameters_.refit_iterations; ++iteration) {
    inliers.clear();
    selected.clear();
    for (std::size_t i = 0; i < rotated.size(); ++i) {
      const Eigen::Vector2d& p = rotated[i];
      if (std::abs(cylinder_handle_detail::hypot(p.x(), p.y() - centre_y) - radius) <= shell) {
        inliers.push_back(p);
        selected.push_back(i);
      }
    }
    if (inliers.size() < 3)
      break;
    if (fitted_all ? inliers.size() == rotated.size() : selected == fitted)
      break;
    fitted_all = false;
    fitted.swap(selected);
    const double refit = fitCentreY(inliers, radius, y_min, y_max, centre_y);
    if (refit == centre_y)
      break;
    centre_y = refit;
  }

  double z_min = std::numeric_limits<double>::infinity();
  for (const auto& p : points)
    z_min = std::min(z_min, p.z());
  Result& r = result_;
  const Eigen::Vector2d axis_xy = centroid + axis_x * v + centre_y * u;
  r.axis_point = Eigen::Vector3d(axis_xy.x(), axis_xy.y(), z_min);
  r.axis_direction = Eigen::Vector3d::UnitZ();
  r.radius = radius;

  const double limit = radius + shell;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  r.handle_indices.clear();
  for (std::size_t i = 0; i < points.size(); ++i) {
    if ((points[i].head<2>() - axis_xy).norm() > limit) {
      r.handle_indices.push_back(point_indices[i]);
      sum += points[i];
    }
  }
  r.ratio = static_cast<double>(r.handle_indices.size()) / static_cast<double>(points.size());
  r.handle_centroid =
      r.handle_indices.empty() ? r.axis_point : Eigen::Vector3d(sum / r.handle_indices.size());

  // The rotation taking u onto +Y, in [0, pi).
  double angle = std::fmod(0.5 * M_PI - line_angle + 2.0 * M_PI, M_PI);
  r.symmetry_angle = angle >= M_PI ? 0.0 : angle;
  const bool handle_towards_minus =
      !r.handle_indices.empty() && (r.handle_centroid.template head<2>() - axis_xy).dot(u) < 0.0;
  r.symmetry_direction = Eigen::Vector3d(u.x(), u.y(), 0.0) * (handle_towards_minus ? -1.0 : 1.0);
  r.value = static_cast<float>(1.0 - std::exp(-parameters_.c * r.ratio));
}

}  // namespace pcl_grasp
