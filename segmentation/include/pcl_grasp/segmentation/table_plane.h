#pragma once

#include <pcl/types.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace pcl_grasp
{
/** The supporting plane TablePlaneSegmentation found in a cloud, in the cloud's frame. */
struct TablePlane
{
  /** False when no plane qualified; problem then says why, and nothing else is meaningful. */
  bool found = false;
  std::string problem;
  /** (a, b, c, d): a x + b y + c z + d = 0, (a, b, c) of unit length and pointing up, towards
   * the side the sensor sees (the objects' side): a point's height above the table is
   * n . p + d. */
  Eigen::Vector4f coefficients = Eigen::Vector4f(0.f, 0.f, 1.f, 0.f);
  /** The table's points, indices into the input cloud (row-major for an organized cloud), within
   * the distance threshold of the plane. */
  pcl::Indices inliers;
  /** The convex hull of the inliers projected onto the plane, in order around it (at least three
   * vertices when found). */
  std::vector<Eigen::Vector3f> hull;
  /** How many candidate planes (organized: regions; unorganized: RANSAC planes) were looked at. */
  std::size_t candidates = 0;

  Eigen::Vector3f
  normal() const
  {
    return coefficients.head<3>();
  }
  /** Signed height of a point above the plane (negative below it). */
  float
  height(const Eigen::Vector3f& point) const
  {
    return coefficients.head<3>().dot(point) + coefficients[3];
  }
};

}  // namespace pcl_grasp
