#pragma once

#include <pcl_grasp/core/triangle_mesh.h>

#include <Eigen/Core>

#include <vector>

namespace pcl_grasp
{
namespace synthetic
{
/** Upper bound of every segment count taken by the synthetic generators, so that a count read from
 * a command line cannot exhaust memory (65536 segments around a 100-point profile is 6.5 M
 * vertices). */
constexpr int kMaxSegments = 1 << 16;

/** Closed, outward-wound surface of revolution about the Z axis.
 *
 * profile_rz is a closed polygon in the (r, z) half-plane (r >= 0, metres); the segment from the
 * last point back to the first is implied. It may run either way round: the region it encloses
 * becomes the solid. Points with r == 0 lie on the axis and become single pole vertices (no
 * degenerate triangles); a segment with both ends on the axis adds nothing. A thin-walled vessel is
 * one such polygon: up the outside, over the lip, down the inside, along the floor to the axis.
 * Each point off the axis becomes a ring of `segments` vertices, the first on the +X axis.
 *
 * Because every band between two rings is a frustum of a regular-polygon pyramid, the volume is
 * exactly segments * sin(2 pi / segments) / (2 pi) times that of the smooth solid of revolution of
 * the profile polygon.
 *
 * The polygon must be simple (not self-intersecting); this is not checked. Throws ParameterError
 * for fewer than 3 points, a negative or non-finite coordinate, two consecutive equal points, a
 * polygon of zero area, or segments outside [3, kMaxSegments]. */
TriangleMesh makeLathe(const std::vector<Eigen::Vector2f>& profile_rz, int segments);

}  // namespace synthetic
}  // namespace pcl_grasp
