#pragma once

#include <pcl_grasp/core/triangle_mesh.h>

namespace pcl_grasp
{
namespace synthetic
{
/** Closed, outward-wound box of size_x by size_y by size_z metres, centred on the Z axis with its
 * base on z = 0 (as an object standing on a table). 12 triangles. */
TriangleMesh makeBox(float size_x, float size_y, float size_z);

/** Closed UV sphere of the given radius, centred at (0, 0, radius) so that it rests on z = 0.
 * segments around the Z axis (>= 3), rings from pole to pole (>= 2). */
TriangleMesh makeSphere(float radius, int segments = 48, int rings = 24);

/** Closed cylinder of the given radius and height about the Z axis, base on z = 0 (flat caps). */
TriangleMesh makeCylinder(float radius, float height, int segments = 64);

}  // namespace synthetic
}  // namespace pcl_grasp
