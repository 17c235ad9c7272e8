#pragma once

#include <pcl_grasp/core/oriented_box.h>

#include <pcl/types.h>

#include <Eigen/Core>

namespace pcl_grasp
{
/** One object TabletopObjectExtraction cut out of a cloud, in the cloud's frame. */
struct TabletopObject
{
  /** Its points: indices into the input cloud, ascending (row-major for an organized cloud). */
  pcl::Indices indices;
  /** The mean of its points. */
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
  /** The box around its points: the third axis is the table's normal, the first the major axis
   * of the points' spread along the table (seen from above). */
  OrientedBox box;
  /** Its lowest and highest point above the table, m. */
  float min_height_m = 0.f;
  float max_height_m = 0.f;
};

}  // namespace pcl_grasp
