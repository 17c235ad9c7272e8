#pragma once

#include <pcl_grasp/classifiers/object_views.h>
#include <pcl_grasp/core/triangle_mesh.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstddef>
#include <vector>

namespace pcl_grasp
{
struct HandleVisibilityParameters
{
  std::size_t sample_points = 20000;  ///< surface points drawn to find the handle; >= 1000
  double near_m = 0.005;  ///< a handle point is seen when a view point is this close (metres); > 0
  /** A view shows the handle when at least this share of the handle's points is seen; in (0, 1]. */
  double min_seen_fraction = 0.1;
  /** Fewer handle points than this in the whole sample: no handle found, every view shows it. */
  std::size_t min_handle_points = 50;
};

/** Whether each partial view of a mug shows its handle: the handle is found on a dense sample of
 * the whole mesh (CylinderHandleEstimation's handle points: outside the fitted body's shell), put
 * into each view's frame with the view's pose (ViewPose::mesh_to_view), and counted as seen where
 * a view point lies within near_m. A view that sees less than min_seen_fraction of it is a
 * "hidden handle" view: the camera looks at the mug from behind, and no signature can see the
 * handle there (report such views apart, as the real segments' mug_hidden_handle).
 *
 * upright_mesh is the mesh makeViews was given; views and poses are what it returned (same size).
 * Throws InputError for views and poses of different sizes, ParameterError for bad parameters. */
std::vector<bool>
handleVisibleInViews(const TriangleMesh& upright_mesh,
                     const std::vector<pcl::PointCloud<pcl::PointXYZ>>& views,
                     const std::vector<ViewPose>& poses,
                     const HandleVisibilityParameters& parameters = {});

}  // namespace pcl_grasp
