#pragma once

// Intersection of two convex polygons by Sutherland-Hodgman clipping, for the handle fit's
// symmetry search, which clips a top view against its mirror image about a hundred times.

#include <pcl_grasp/features/impl/convex_hull_2d.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace pcl_grasp
{
namespace convex_intersection
{
/** Scratch space of intersectConvex, kept by the caller between calls: the polygon being clipped
 * as a ring of vertices linked both ways, with each vertex's side of the clip edge. */
struct ClipRing
{
  struct Vertex
  {
    Eigen::Vector2d point;
    double side;
    std::uint32_t next, previous;
    std::uint32_t side_edge;  // 1 + the clip edge that side is of; 0: none yet
  };
  std::vector<Vertex> vertices;
};

/** Intersection of two counter-clockwise convex polygons (Sutherland-Hodgman), in output.
 *
 * The output is the plain algorithm's, vertex for vertex and bit for bit: every vertex is kept
 * or dropped on the sign of the same cross product, the crossings are computed alike, and the
 * output starts where the plain algorithm's does. What is saved, with the clip edges coming in
 * order around the polygon: each edge's cut is found by a short walk from the last one, and it
 * is spliced into the ring, instead of every vertex being tested and copied for every edge.
 *
 * The walk goes down from the last cut to the vertex of the least side, then out while the sides
 * stay below a margin. Every other vertex is then farther inside than the margin (the sides along
 * a convex polygon fall to one minimum and rise to one maximum; the margin and the rise tolerance
 * lie far above the rounding of a side, and of the crossings that make the polygon convex only to
 * within rounding), so it is kept, as the plain algorithm keeps it. Where the walk does not end
 * within the polygon (or at a NaN), every side is computed. */
inline void
intersectConvex(const std::vector<Eigen::Vector2d>& subject,
                const std::vector<Eigen::Vector2d>& clip, std::vector<Eigen::Vector2d>& output,
                ClipRing& ring)
{
  const std::size_t m = clip.size();
  if (subject.empty() || m == 0) {
    output.assign(subject.begin(), subject.end());
    return;
  }
  const auto n0 = static_cast<std::uint32_t>(subject.size());
  std::vector<ClipRing::Vertex>& vertices = ring.vertices;
  vertices.resize(n0);
  for (std::uint32_t i = 0; i < n0; ++i)
    vertices[i] = {subject[i], 0.0, i + 1 == n0 ? 0 : i + 1, i == 0 ? n0 - 1 : i - 1, 0};

  // Sides are cross products, of the order of the squared size of the polygons.
  double size2 = 0.0;
  for (const auto* polygon : {&subject, &clip})
    for (const auto& p : *polygon)
      size2 = std::max(size2, p.squaredNorm());
  const double margin = 1e-9 * size2, rise_tolerance = 1e-12 * size2;
  // Small polygons are cheaper to test whole.
  constexpr std::size_t kWalkFrom = 24;

  std::uint32_t head = 0;  // where the plain algorithm's polygon starts
  std::size_t count = n0;
  bool have_cursor = false;
  std::uint32_t cursor = 0;
  const auto link = [&vertices](std::uint32_t from, std::uint32_t to) {
    vertices[from].next = to;
    vertices[to].previous = from;
  };
  for (std::size_t e = 0; e < m && count > 0; ++e) {
    const Eigen::Vector2d& a = clip[e];
    const Eigen::Vector2d& b = clip[(e + 1) % m];
    const auto stamp = static_cast<std::uint32_t>(e + 1);
    const auto side = [&](std::uint32_t v) {
      ClipRing::Vertex& vertex = vertices[v];
      if (vertex.side_edge != stamp) {
        vertex.side = convex_hull_2d::cross(a, b, vertex.point);
        vertex.side_edge = stamp;
      }
      return vertex.side;
    };
    // One step of a walk, from i to j (backwards if not forward) and its side; false once the
    // walk has taken more steps than there are vertices, or at a NaN.
    const auto walkOn = [&](std::uint32_t i, bool forward, std::size_t& steps, std::uint32_t& j,
                            double& value) {
      j = forward ? vertices[i].next : vertices[i].previous;
      if (++steps > count)
        return false;
      value = side(j);
      return value == value;
    };

    // The vertices that may be outside: first to last along the ring, between two inside ones.
    std::uint32_t first = 0, last = 0, before = 0, after = 0, least = cursor;
    bool walked = have_cursor && count >= kWalkFrom && std::isfinite(size2);
    if (walked) {
      double least_side = side(cursor);
      walked = least_side == least_side;
      // Downhill both ways: from a slope one way ends at once, from a flat or a peak both descend.
      std::size_t visited = 1;
      for (const bool forward : {true, false}) {
        std::uint32_t i = cursor;
        double current = vertices[cursor].side;
        while (walked) {
          std::uint32_t j;
          double next;
          if (!walkOn(i, forward, visited, j, next) || j == cursor) {
            walked = false;
            break;
          }
          if (!(next <= current + rise_tolerance))
            break;
          i = j;
          current = next;
          if (current < least_side) {
            least_side = current;
            least = i;
          }
        }
      }
      if (walked && least_side >= margin) {
        cursor = least;
        continue;
      }
      // Out from the least side while the sides stay below the margin; the first vertex past on
      // either end has its side computed too (it is inside, and a crossing may need it).
      std::size_t run = 1;
      first = last = least;
      for (const bool forward : {true, false}) {
        std::uint32_t i = least;
        while (walked) {
          std::uint32_t j;
          double next;
          if (!walkOn(i, forward, run, j, next)) {
            walked = false;
            break;
          }
          if (!(next < margin)) {
            (forward ? after : before) = j;
            break;
          }
          i = j;
        }
        (forward ? last : first) = i;
      }
    }
    if (!walked) {
      // Every side; the ring is then cut open at an inside vertex, if there is one.
      std::size_t outside = 0;
      std::uint32_t v = head;
      for (std::size_t k = 0; k < count; ++k, v = vertices[v].next)
        outside += static_cast<std::size_t>(!(side(v) >= 0.0));
      have_cursor = false;
      if (outside == count) {
        count = 0;
        break;
      }
      if (outside == 0)
        continue;
      // The run of outside vertices around the first one from the head, if it holds them all (as
      // on a convex polygon), else every vertex but an inside one.
      const auto isOutside = [&vertices](std::uint32_t v) { return !(vertices[v].side >= 0.0); };
      first = head;
      while (!isOutside(first))
        first = vertices[first].next;
      last = first;
      std::size_t run = 1;
      for (; isOutside(vertices[first].previous); ++run)
        first = vertices[first].previous;
      for (; isOutside(vertices[last].next); ++run)
        last = vertices[last].next;
      before = vertices[first].previous;
      after = vertices[last].next;
      if (run != outside) {
        after = before;
        first = vertices[before].next;
        last = vertices[before].previous;
      }
    }

    // The plain algorithm, from before to after: each vertex kept if inside, and a crossing
    // between each two neighbours on different sides. A dropped head gives way to the crossing
    // that ends its outside run, where the plain algorithm's output then starts.
    bool any_crossing = false, head_dropped = false;
    std::uint32_t tail = before;  // the last vertex of the clipped chain so far
    std::uint32_t u = before;
    bool u_inside = true;
    // Inlined, so that the two crossings' divisions of an edge overlap (GCC 12 made it a call).
    const auto cross_to = [&](std::uint32_t v) __attribute__((always_inline)) {
      const Eigen::Vector2d p = vertices[u].point;
      const double sp = vertices[u].side;
      const double sq = vertices[v].side;
      const auto x = static_cast<std::uint32_t>(vertices.size());
      const Eigen::Vector2d crossing = p + (vertices[v].point - p) * (sp / (sp - sq));
      vertices.push_back({crossing, 0.0, 0, 0, 0});
      link(tail, x);
      tail = x;
      ++count;
      if (!any_crossing) {
        // The next edge's cut starts about here.
        cursor = x;
        any_crossing = true;
      }
      if (!u_inside && head_dropped) {
        head = x;
        head_dropped = false;
      }
    };
    for (std::uint32_t v = first;;) {
      const std::uint32_t following = vertices[v].next;
      const bool v_inside = side(v) >= 0.0;
      if (v_inside != u_inside)
        cross_to(v);
      if (v_inside) {
        link(tail, v);
        tail = v;
      } else {
        head_dropped = head_dropped || v == head;
        --count;
      }
      u = v;
      u_inside = v_inside;
      if (v == last)
        break;
      v = following;
    }
    if (!u_inside)
      cross_to(after);
    link(tail, after);
    if (!any_crossing)
      cursor = least;  // nothing was cut: the walk's least side (or, unwalked, none)
    have_cursor = any_crossing || walked;
  }

  output.resize(count);
  std::uint32_t v = head;
  for (std::size_t k = 0; k < count; ++k, v = vertices[v].next)
    output[k] = vertices[v].point;
}

/** intersectConvex with scratch space of its own. */
inline std::vector<Eigen::Vector2d>
intersectConvex(const std::vector<Eigen::Vector2d>& subject,
                const std::vector<Eigen::Vector2d>& clip)
{
  std::vector<Eigen::Vector2d> output;
  ClipRing ring;
  intersectConvex(subject, clip, output, ring);
  return output;
}

}  // namespace convex_intersection

}  // namespace pcl_grasp
