#pragma once

// Exact triangle queries GraspQuality runs in the grasp frame, where every gripper part is an
// axis-aligned box (not installed). Double precision throughout: a grasp frame far from the
// mesh's origin would otherwise cost the float vertices their last digits.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>
#include <vector>

namespace pcl_grasp
{
namespace quality_detail
{
using Vector3d = Eigen::Vector3d;
using Triangle = std::array<Vector3d, 3>;

/** Closed axis-aligned box [lo, hi]. */
struct Box
{
  Vector3d lo = Vector3d::Zero();
  Vector3d hi = Vector3d::Zero();

  Vector3d
  centre() const
  {
    return 0.5 * (lo + hi);
  }
  Box
  grown(double margin) const
  {
    return {lo.array() - margin, hi.array() + margin};
  }
};

inline bool
boundsOverlap(const Vector3d& lo_a, const Vector3d& hi_a, const Vector3d& lo_b,
              const Vector3d& hi_b)
{
  return (lo_a.array() <= hi_b.array()).all() && (lo_b.array() <= hi_a.array()).all();
}

/** Separating axis test of a triangle against a closed box (Akenine-Moeller's 13 axes: the box's
 * 3 face normals, the triangle's normal and the 9 edge cross products). Touching counts as
 * overlapping; a degenerate triangle is tested on the axes that remain. */
inline bool
triangleOverlapsBox(const Triangle& triangle, const Box& box)
{
  const Vector3d centre = box.centre();
  const Vector3d half = 0.5 * (box.hi - box.lo);
  const Vector3d v[3] = {triangle[0] - centre, triangle[1] - centre, triangle[2] - centre};

  for (int axis = 0; axis < 3; ++axis) {
    const double lo = std::min({v[0][axis], v[1][axis], v[2][axis]});
    const double hi = std::max({v[0][axis], v[1][axis], v[2][axis]});
    if (lo > half[axis] || hi < -half[axis])
      return false;
  }

  const Vector3d edges[3] = {v[1] - v[0], v[2] - v[1], v[0] - v[2]};
  for (const Vector3d& edge : edges)
    for (int axis = 0; axis < 3; ++axis) {
      const Vector3d direction = Vector3d::Unit(axis).cross(edge);
      const double p0 = direction.dot(v[0]), p1 = direction.dot(v[1]), p2 = direction.dot(v[2]);
      const double radius = half.dot(direction.cwiseAbs());
      if (std::min({p0, p1, p2}) > radius || std::max({p0, p1, p2}) < -radius)
        return false;
    }

  const Vector3d normal = edges[0].cross(edges[1]);
  const double distance = normal.dot(v[0]);
  return std::abs(distance) <= half.dot(normal.cwiseAbs());
}

/** A convex polygon: a triangle clipped by up to 7 planes has at most 10 corners. */
struct Polygon
{
  std::array<Vector3d, 10> points;
  int size = 0;
};

/** Keeps the part of polygon with sign * (p[axis] - bound) <= 0 (Sutherland-Hodgman). */
inline Polygon
clipAgainstPlane(const Polygon& polygon, int axis, double bound, double sign)
{
  Polygon kept;
  for (int i = 0; i < polygon.size; ++i) {
    const Vector3d& a = polygon.points[i];
    const Vector3d& b = polygon.points[(i + 1) % polygon.size];
    const double da = sign * (a[axis] - bound), db = sign * (b[axis] - bound);
    if (da <= 0.0 && kept.size < static_cast<int>(kept.points.size()))
      kept.points[kept.size++] = a;
    if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0))
      if (kept.size < static_cast<int>(kept.points.size()))
        kept.points[kept.size++] = a + (da / (da - db)) * (b - a);
  }
  return kept;
}

/** The part of the triangle inside the closed box (size 0 if none). */
inline Polygon
clipToBox(const Triangle& triangle, const Box& box)
{
  Polygon polygon;
  polygon.points[0] = triangle[0];
  polygon.points[1] = triangle[1];
  polygon.points[2] = triangle[2];
  polygon.size = 3;
  for (int axis = 0; axis < 3 && polygon.size > 0; ++axis) {
    polygon = clipAgainstPlane(polygon, axis, box.hi[axis], 1.0);
    if (polygon.size > 0)
      polygon = clipAgainstPlane(polygon, axis, box.lo[axis], -1.0);
  }
  return polygon;
}

/** The point of the polygon nearest to the line through the origin along axis 1 (distance
 * measured in the plane of axes 0 and 2); plane_normal is that of the triangle the polygon was
 * cut from. false for an empty polygon. */
inline bool
closestPointToAxis1(const Polygon& polygon, const Vector3d& plane_normal, Vector3d& point,
                    double& distance)
{
  if (polygon.size == 0)
    return false;
  double best = std::numeric_limits<double>::infinity();
  double doubled_area = 0.0, scale2 = 0.0;
  bool has_positive = false, has_negative = false;
  for (int i = 0; i < polygon.size; ++i) {
    const Vector3d& a = polygon.points[i];
    const Vector3d& b = polygon.points[(i + 1) % polygon.size];
    const Eigen::Vector2d a2(a.x(), a.z()), ab2(b.x() - a.x(), b.z() - a.z());
    const double length2 = ab2.squaredNorm();
    const double s = length2 > 0.0 ? std::clamp(-a2.dot(ab2) / length2, 0.0, 1.0) : 0.0;
    const double d = (a2 + s * ab2).norm();
    if (d < best) {
      best = d;
      point = a + s * (b - a);
    }
    // Which side of the edge the axis passes (the sign of ab x (origin - a)).
    const double side = ab2.x() * (-a2.y()) - ab2.y() * (-a2.x());
    has_positive |= side > 0.0;
    has_negative |= side < 0.0;
    doubled_area += a2.x() * (a2.y() + ab2.y()) - a2.y() * (a2.x() + ab2.x());
    scale2 += length2;
  }
  // The axis may pierce the polygon's interior (inside every edge, either winding); a polygon
  // seen edge-on along the axis has no interior to pierce.
  if (best > 0.0 && polygon.size >= 3 && !(has_positive && has_negative) &&
      std::abs(doubled_area) > 1e-9 * scale2 && std::abs(plane_normal.y()) > 0.0) {
    const Vector3d& p = polygon.points[0];
    const double y = p.y() + (plane_normal.x() * p.x() + plane_normal.z() * p.z()) /
                                 plane_normal.y();
    if (std::isfinite(y)) {
      point = Vector3d(0.0, y, 0.0);
      best = 0.0;
    }
  }
  distance = best;
  return true;
}

/** Closest point of the triangle to p (Ericson, Real-Time Collision Detection, 5.1.5). */
inline Vector3d
closestPointOnTriangle(const Vector3d& p, const Triangle& triangle)
{
  const Vector3d& a = triangle[0];
  const Vector3d& b = triangle[1];
  const Vector3d& c = triangle[2];
  const Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0)
    return a;
  const Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3)
    return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
    return a + (d1 / (d1 - d3)) * ab;
  const Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6)
    return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
    return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double sum = va + vb + vc;
  if (!(sum > 0.0))  // degenerate triangle: the nearest of its corners is good enough
    return (a - p).squaredNorm() <= (b - p).squaredNorm()
               ? ((a - p).squaredNorm() <= (c - p).squaredNorm() ? a : c)
               : ((b - p).squaredNorm() <= (c - p).squaredNorm() ? b : c);
  return a + ab * (vb / sum) + ac * (vc / sum);
}

/** Moeller-Trumbore: whether the ray origin + t direction, t > 0, crosses the triangle. */
inline bool
rayCrossesTriangle(const Vector3d& origin, const Vector3d& direction, const Triangle& triangle)
{
  const Vector3d e1 = triangle[1] - triangle[0], e2 = triangle[2] - triangle[0];
  const Vector3d p = direction.cross(e2);
  const double determinant = e1.dot(p);
  if (std::abs(determinant) < 1e-300)
    return false;
  const double inverse = 1.0 / determinant;
  const Vector3d s = origin - triangle[0];
  const double u = s.dot(p) * inverse;
  if (u < 0.0 || u > 1.0)
    return false;
  const Vector3d q = s.cross(e1);
  const double v = direction.dot(q) * inverse;
  if (v < 0.0 || u + v > 1.0)
    return false;
  return e2.dot(q) * inverse > 0.0;
}

/** Whether the ray origin + t direction, t >= 0, meets the closed bounds [lo, hi]
 * (inverse_direction: the direction's component-wise inverse; no component may be 0). */
inline bool
rayHitsBounds(const Vector3d& origin, const Vector3d& inverse_direction, const Vector3d& lo,
              const Vector3d& hi)
{
  double t_lo = 0.0, t_hi = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    const double t0 = (lo[axis] - origin[axis]) * inverse_direction[axis];
    const double t1 = (hi[axis] - origin[axis]) * inverse_direction[axis];
    t_lo = std::max(t_lo, std::min(t0, t1));
    t_hi = std::min(t_hi, std::max(t0, t1));
  }
  return t_lo <= t_hi;
}

/** A bounding-volume hierarchy over the triangles' bounds (median split on the longest axis),
 * so that a grasp's boxes visit the triangles near them only. Queries are conservative: they
 * visit every triangle whose bounds overlap, and some more; the caller tests exactly. */
class TriangleTree
{
public:
  /** lo[i], hi[i]: the bounds of triangle i. */
  void
  build(const std::vector<Eigen::Vector3f>& lo, const std::vector<Eigen::Vector3f>& hi)
  {
    order_.resize(lo.size());
    std::iota(order_.begin(), order_.end(), 0);
    nodes_.clear();
    nodes_.reserve(lo.size() + 1);  // leaves hold >= 2 triangles: fewer than n nodes
    if (lo.empty())
      return;
    struct Pending
    {
      int node, first, count;
    };
    std::vector<Pending> pending;
    nodes_.emplace_back();
    pending.push_back({0, 0, static_cast<int>(lo.size())});
    while (!pending.empty()) {
      const Pending job = pending.back();
      pending.pop_back();
      Eigen::Vector3f node_lo = lo[order_[job.first]], node_hi = hi[order_[job.first]];
      for (int k = job.first + 1; k < job.first + job.count; ++k) {
        node_lo = node_lo.cwiseMin(lo[order_[k]]);
        node_hi = node_hi.cwiseMax(hi[order_[k]]);
      }
      Node& node = nodes_[job.node];
      node.lo = node_lo;
      node.hi = node_hi;
      node.first = job.first;
      node.count = job.count;
      if (job.count <= kLeafSize)
        continue;
      int axis = 0;
      (node_hi - node_lo).maxCoeff(&axis);
      const int half = job.count / 2;
      std::nth_element(order_.begin() + job.first, order_.begin() + job.first + half,
                       order_.begin() + job.first + job.count, [&](int a, int b) {
                         return lo[a][axis] + hi[a][axis] < lo[b][axis] + hi[b][axis];
                       });
      // Depth first: the left child follows its parent; the right one is found by index.
      const int left = static_cast<int>(nodes_.size());
      nodes_.emplace_back();
      const int right = static_cast<int>(nodes_.size());
      nodes_.emplace_back();
      nodes_[job.node].left = left;
      nodes_[job.node].right = right;
      nodes_[job.node].count = 0;
      pending.push_back({right, job.first + half, job.count - half});
      pending.push_back({left, job.first, half});
    }
  }

  /** Calls visit(i) for the triangles whose bounds may overlap the box, which is given in a
   * frame: world = rotation * local + origin. */
  template <typename Visit>
  void
  query(const Box& box, const Eigen::Matrix3d& rotation, const Vector3d& origin,
        Visit&& visit) const
  {
    queryBest(
        box, rotation, origin, [](const Vector3d&, const Vector3d&) { return 0.0; },
        [] { return std::numeric_limits<double>::infinity(); }, visit);
  }

  /** As query, for a search that keeps the triangle of least cost: skips the nodes whose
   * lower_bound(local_lo, local_hi) (a lower bound of the cost of anything in the node's bounds,
   * given in the box's frame) exceeds cutoff(), and visits the cheaper child first. */
  template <typename LowerBound, typename Cutoff, typename Visit>
  void
  queryBest(const Box& box, const Eigen::Matrix3d& rotation, const Vector3d& origin,
            const LowerBound& lower_bound, const Cutoff& cutoff, Visit&& visit) const
  {
    if (nodes_.empty())
      return;
    const Vector3d centre = rotation * box.centre() + origin;
    const Vector3d world_half = rotation.cwiseAbs() * (0.5 * (box.hi - box.lo));
    const Vector3d world_lo = centre - world_half, world_hi = centre + world_half;
    const Eigen::Matrix3d to_local = rotation.transpose();
    const Eigen::Matrix3d to_local_abs = to_local.cwiseAbs();
    // Two of the separating-axis families, the world axes and then the box's own; the cost of a
    // node that overlaps (infinite for one that does not).
    auto cost = [&](const Node& node) {
      const Vector3d lo = node.lo.cast<double>(), hi = node.hi.cast<double>();
      if (!boundsOverlap(lo, hi, world_lo, world_hi))
        return std::numeric_limits<double>::infinity();
      const Vector3d local_centre = to_local * (0.5 * (lo + hi) - origin);
      const Vector3d local_half = to_local_abs * (0.5 * (hi - lo));
      const Vector3d local_lo = local_centre - local_half, local_hi = local_centre + local_half;
      if (!boundsOverlap(local_lo, local_hi, box.lo, box.hi))
        return std::numeric_limits<double>::infinity();
      return lower_bound(local_lo.cwiseMax(box.lo), local_hi.cwiseMin(box.hi));
    };
    struct Entry
    {
      int node;
      double cost;
    };
    Entry stack[128];  // depth <= log2(2^31 / kLeafSize) + 1: the median split is balanced
    int top = 0;
    const double root_cost = cost(nodes_[0]);
    if (std::isfinite(root_cost))
      stack[top++] = {0, root_cost};
    while (top > 0) {
      const Entry entry = stack[--top];
      if (entry.cost > cutoff())
        continue;
      const Node& node = nodes_[entry.node];
      if (node.count > 0) {
        for (int k = node.first; k < node.first + node.count; ++k)
          visit(order_[k]);
        continue;
      }
      Entry left{node.left, cost(nodes_[node.left])}, right{node.right, cost(nodes_[node.right])};
      if (left.cost > right.cost)
        std::swap(left, right);
      if (std::isfinite(right.cost))
        stack[top++] = right;
      if (std::isfinite(left.cost))
        stack[top++] = left;
    }
  }

  /** Calls visit(i) for the triangles whose bounds the ray origin + t direction, t >= 0, may
   * cross (no component of direction may be 0). */
  template <typename Visit>
  void
  queryRay(const Vector3d& origin, const Vector3d& direction, Visit&& visit) const
  {
    if (nodes_.empty())
      return;
    const Vector3d inverse = direction.cwiseInverse();
    int stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& node = nodes_[stack[--top]];
      if (!rayHitsBounds(origin, inverse, node.lo.cast<double>(), node.hi.cast<double>()))
        continue;
      if (node.count > 0) {
        for (int k = node.first; k < node.first + node.count; ++k)
          visit(order_[k]);
        continue;
      }
      stack[top++] = node.right;
      stack[top++] = node.left;
    }
  }

private:
  static constexpr int kLeafSize = 4;

  struct Node
  {
    Eigen::Vector3f lo, hi;
    int first = 0, count = 0;  ///< the triangles of a leaf (count > 0)
    int left = -1, right = -1;
  };

  std::vector<Node> nodes_;
  std::vector<int> order_;
};

}  // namespace quality_detail
}  // namespace pcl_grasp
