#pragma once

#include <pcl_grasp/render/canvas.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <visualization_msgs/MarkerArray.h>

namespace pcl_grasp_ros
{
/** An RViz-like picture of what the node published, drawn with the project's own renderer
 * (pcl_grasp::render; Debian's VTK has no offscreen backend): the cloud in its colours, seen from
 * the camera (the cloud frame's origin, an optical frame: +Z forward, +Y down; vertical field of
 * view vertical_fov_rad), and over it every ADD marker of the array: CUBEs (translucent ones as
 * edges, opaque ones filled), ARROWs by two points, TEXT_VIEW_FACING labels. Markers must be in
 * the cloud's frame. */
pcl_grasp::Canvas
markerSnapshot(const visualization_msgs::MarkerArray& markers,
               const pcl::PointCloud<pcl::PointXYZRGB>& cloud, int width = 640, int height = 480,
               float vertical_fov_rad = 0.86f);

}  // namespace pcl_grasp_ros
