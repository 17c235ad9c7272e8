#pragma once

#include <pcl_grasp/core/triangle_mesh.h>

namespace pcl_grasp
{
namespace synthetic
{
/** Closed, outward-wound segment of a torus: a tube of radius minor_radius swept along the arc of
 * radius major_radius about the Z axis in the XY plane, from start_angle_rad to end_angle_rad
 * (counter-clockwise about +Z, from +X), closed by a flat cap at each end. Used for mug handles.
 *
 * arc_segments straight pieces along the arc (>= 1), tube_segments around the tube (>= 3), both at
 * most kMaxSegments (lathe.h). The first vertex of every tube ring points away from the Z axis, so
 * with an even arc_segments the point of the tube farthest out in the middle of the arc is a
 * vertex. The volume is exactly arc_segments * sin(span / arc_segments) * major_radius times the
 * area of the tube's polygon, tube_segments / 2 * minor_radius^2 * sin(2 pi / tube_segments).
 *
 * Throws ParameterError unless 0 < minor_radius < major_radius (finite) and
 * 0 < end_angle_rad - start_angle_rad <= 2 pi. */
TriangleMesh makeTorusSegment(float major_radius, float minor_radius, float start_angle_rad,
                              float end_angle_rad, int arc_segments = 32, int tube_segments = 16);

}  // namespace synthetic
}  // namespace pcl_grasp
