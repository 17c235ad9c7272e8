#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace pcl_grasp
{
/** The frame an object on a table is seen in by the single-object Pipeline (and the one the
 * real_segments dataset uses): the origin is the object's centroid projected onto the table
 * plane, +Z the table's normal (up), +X horizontal from the sensor towards the object, +Y = Z x X.
 *
 * \code
 * const auto frame = pcl_grasp::TableFrame::at(table.coefficients, object.centroid, camera);
 * // object points p (cloud frame) -> frame.from_cloud * p; a grasp back: frame.to_cloud
 * \endcode */
struct TableFrame
{
  /** Maps table-frame coordinates to the cloud's frame. */
  Eigen::Isometry3f to_cloud = Eigen::Isometry3f::Identity();
  /** Maps the cloud's frame to the table frame (to_cloud's inverse). */
  Eigen::Isometry3f from_cloud = Eigen::Isometry3f::Identity();
  /** The sensor's position in the table frame. */
  Eigen::Vector3f sensor = Eigen::Vector3f::Zero();

  /** The frame of the object whose centroid is given, on the plane (a, b, c, d) whose normal
   * points up, seen from the sensor (all in the cloud's frame). When the sensor stands straight
   * above the centroid, +X is the cloud's +X (or, if that is the normal, +Y) laid onto the table.
   * Throws InputError for a non-finite plane, centroid or sensor or a zero normal. */
  static TableFrame
  at(const Eigen::Vector4f& plane, const Eigen::Vector3f& centroid, const Eigen::Vector3f& sensor);
};

}  // namespace pcl_grasp
