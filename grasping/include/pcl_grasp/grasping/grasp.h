#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace pcl_grasp
{
/** A parallel-gripper grasp, like GPD's Hand: where the object is held, from which direction, how
 * wide the fingers open, and how it was found.
 *
 * position is the gripping point: the point between the two fingertips' pads where the object is
 * held (the paper's getGrippingPoint). frame is right-handed, its columns:
 * - approach: the direction the gripper moves in to reach position (from the palm towards the
 *   object; the paper's getGrippingVector);
 * - closing: the direction the fingers close along (either sign);
 * - axis: approach x closing, the third direction.
 * Units are those of the cloud (metres for the apps). */
struct Grasp
{
  Eigen::Vector3f position = Eigen::Vector3f::Zero();
  Eigen::Matrix3f frame = Eigen::Matrix3f::Identity();
  /** Opening needed to close on the object at position, metres, >= 0. */
  float width = 0.f;
  /** Strategy-specific confidence in [0, 1] (1: the strategy's own assumptions hold fully). */
  float score = 0.f;
  /** The estimator that produced it, e.g. "bottle_side", "plate_rim", "mug_handle",
   * "hough_handle". */
  std::string strategy;
  /** The class the grasp was planned for ("bottle", "plate", "mug", or "unknown"). */
  std::string object_class;
  /** False when the strategy itself knows the grasp cannot work (e.g. wider than the gripper
   * opens) and no fallback did better; warnings then say why. */
  bool feasible = true;
  /** Fallbacks taken and problems found, one short sentence each. */
  std::vector<std::string> warnings;

  Eigen::Vector3f
  approach() const
  {
    return frame.col(0);
  }
  Eigen::Vector3f
  closing() const
  {
    return frame.col(1);
  }
  Eigen::Vector3f
  axis() const
  {
    return frame.col(2);
  }

  /** A right-handed frame from an approach and a closing direction: both normalised, closing made
   * orthogonal to approach. Throws InputError if either is zero or non-finite, or they are
   * parallel. */
  static Eigen::Matrix3f
  makeFrame(const Eigen::Vector3f& approach, const Eigen::Vector3f& closing);

  /** The same grasp in another frame: position and frame mapped by the rigid transform. */
  Grasp
  transformed(const Eigen::Affine3f& transform) const;
};

}  // namespace pcl_grasp
