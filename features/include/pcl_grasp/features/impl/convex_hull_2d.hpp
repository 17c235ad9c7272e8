#pragma once

// Convex hulls of 2D points, shared by the features (the handle fit's top view, the projected
// ends' outlines). Exact in the sense that matters to them: the vertices are input points, and
// the hull of a set is the same whichever of its inner points are dropped first.

#include <pcl_grasp/core/thread_buffer.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace pcl_grasp
{
namespace convex_hull_2d
{
inline double
cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

/** Sorts points by x, then y: the order Andrew's monotone chain takes. */
inline void
sortForHull(std::vector<Eigen::Vector2d>& points)
{
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
}

/** Counter-clockwise convex hull of points sorted by sortForHull (Andrew's monotone chain),
 * collinear points dropped, starting at the first point. */
inline std::vector<Eigen::Vector2d>
monotoneChain(const std::vector<Eigen::Vector2d>& points)
{
  if (points.size() < 3)
    return points;
  // The chain is built in a buffer kept between calls; only the hull is returned.
  auto& hull = threadBuffer<std::vector<Eigen::Vector2d>, struct MonotoneChainHull>();
  if (hull.size() < 2 * points.size())
    hull.resize(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0)
      --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0)
      --k;
    hull[k++] = points[i];
  }
  return std::vector<Eigen::Vector2d>(hull.begin(), hull.begin() + (k - 1));
}

/** A number that grows with the angle of (x, y) as atan2 does, in [-2, 2], without atan2. */
inline double
pseudoAngle(double x, double y)
{
  const double p = y / (std::abs(x) + std::abs(y));
  return x >= 0.0 ? p : (y >= 0.0 ? 2.0 - p : -2.0 - p);
}

/** Drops the points well inside a polygon of extreme points (Akl-Toussaint) and keeps the others
 * in their order: the dropped ones cannot be hull vertices, and the margin, far above rounding,
 * keeps every point near the hull's boundary, so the hull is the same.
 *
 * The polygon is the hull of the farthest point from the bounding box's centre in each of
 * kSectors equal angles around it. A round outline (a bottle, a can) has nearly all its points
 * near the boundary; a polygon of a few extremes would drop few of them. Each point is tested
 * against the polygon's edges facing its sector and the two next to it (its sector is found by a
 * pseudo-angle, which rounding can put one sector off). */
inline void
keepHullCandidates(std::vector<Eigen::Vector2d>& points)
{
  if (points.size() < 64)
    return;
  Eigen::Vector2d lo = points.front(), hi = points.front();
  for (const auto& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double size = (hi - lo).norm();
  if (!(size > 0.0) || !std::isfinite(size))
    return;
  const double margin = 1e-9 * size * size;
  const Eigen::Vector2d centre = 0.5 * (lo + hi);
  constexpr int kSectors = 128;  // a power of two, below 256 (a sector is a byte)
  const auto sectorOf = [&](const Eigen::Vector2d& d) {
    const double t = pseudoAngle(d.x(), d.y());
    return std::min(kSectors - 1, static_cast<int>((t + 2.0) * (kSectors / 4.0)));
  };

  std::array<std::size_t, kSectors> farthest;
  std::array<double, kSectors> farthest_distance;
  farthest_distance.fill(-1.0);
  // Each point's sector, or kSectors at the centre (kept: not worth testing).
  auto& sector_of = threadBuffer<std::vector<std::uint8_t>, struct HullCandidateSectors>();
  sector_of.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d d = points[i] - centre;
    const double distance = d.squaredNorm();
    if (!(distance > 0.0)) {
      sector_of[i] = kSectors;
      continue;
    }
    const int sector = sectorOf(d);
    sector_of[i] = static_cast<std::uint8_t>(sector);
    if (distance > farthest_distance[sector]) {
      farthest_distance[sector] = distance;
      farthest[sector] = i;
    }
  }
  std::vector<Eigen::Vector2d> extremes;
  for (int k = 0; k < kSectors; ++k)
    if (farthest_distance[k] > 0.0)
      extremes.push_back(points[farthest[k]]);
  sortForHull(extremes);
  std::vector<Eigen::Vector2d> polygon = monotoneChain(extremes);
  const std::size_t m = polygon.size();
  if (m < 3)
    return;
  // The centre must be well inside, 1e-3 of the size from every edge's line: then a point that
  // rounding puts in the wrong sector is near a ray through a vertex, where the edges on both
  // sides of the vertex agree on which side it lies, except within the margin of the vertex.
  for (std::size_t e = 0; e < m; ++e) {
    const Eigen::Vector2d& a = polygon[e];
    const Eigen::Vector2d& b = polygon[(e + 1) % m];
    if (!(cross(a, b, centre) > 1e-3 * size * (b - a).norm()))
      return;
  }

  // Vertices in increasing angle around the centre; edge e runs from vertex e to e + 1.
  std::vector<double> angle(m);
  for (std::size_t e = 0; e < m; ++e)
    angle[e] = pseudoAngle(polygon[e].x() - centre.x(), polygon[e].y() - centre.y());
  const auto first = std::min_element(angle.begin(), angle.end()) - angle.begin();
  std::rotate(polygon.begin(), polygon.begin() + first, polygon.end());
  std::rotate(angle.begin(), angle.begin() + first, angle.end());
  // The edge facing each sector's first direction.
  std::array<std::size_t, kSectors> edge_at;
  std::size_t next = 0;  // vertices [0, next) are at or before the direction
  for (int k = 0; k < kSectors; ++k) {
    const double t = -2.0 + 4.0 * k / kSectors;
    while (next < m && angle[next] <= t)
      ++next;
    edge_at[k] = next == 0 ? m - 1 : next - 1;
  }

  // Edge e as a line: cross(polygon[e], polygon[e + 1], p) = nx d.x + ny d.y - offset with
  // d = p - centre, up to a rounding far below the margin.
  std::array<double, kSectors> nx, ny, offset;
  for (std::size_t e = 0; e < m; ++e) {
    const Eigen::Vector2d a = polygon[e] - centre;
    const Eigen::Vector2d b = polygon[e + 1 == m ? 0 : e + 1] - centre;
    nx[e] = a.y() - b.y();
    ny[e] = b.x() - a.x();
    offset[e] = nx[e] * a.x() + ny[e] * a.y() + margin;
  }

  // Kept in place, in their order (written always, counted when kept: no branch to mispredict).
  Eigen::Vector2d* data = points.data();
  const std::size_t n = points.size();
  std::size_t kept = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d p = data[i];
    const int sector = sector_of[i];
    bool inside = sector < kSectors;
    if (inside) {
      const Eigen::Vector2d d = p - centre;
      const std::size_t from = edge_at[(sector + kSectors - 1) & (kSectors - 1)];
      const std::size_t to = edge_at[(sector + 2) & (kSectors - 1)];
      for (std::size_t e = from;; e = e + 1 == m ? 0 : e + 1) {
        inside = nx[e] * d.x() + ny[e] * d.y() > offset[e];
        if (!inside || e == to)
          break;
      }
    }
    data[kept] = p;
    kept += !inside;
  }
  points.resize(kept);
}

/** Counter-clockwise convex hull (Andrew's monotone chain), collinear points dropped; points is
 * left filtered and sorted. PCL's 2D ConvexHull is not used: it picks its projection plane from
 * rand()-chosen points and can loop forever on collinear input. */
inline std::vector<Eigen::Vector2d>
convexHullOf(std::vector<Eigen::Vector2d>& points)
{
  keepHullCandidates(points);
  sortForHull(points);
  return monotoneChain(points);
}

/** convexHullOf on a copy of the points. */
inline std::vector<Eigen::Vector2d>
convexHull2D(std::vector<Eigen::Vector2d> points)
{
  return convexHullOf(points);
}

}  // namespace convex_hull_2d
}  // namespace pcl_grasp
