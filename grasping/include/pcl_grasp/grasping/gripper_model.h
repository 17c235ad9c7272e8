#pragma once

namespace pcl_grasp
{
/** The parallel gripper the grasps are planned for. Defaults: a common 2-finger adaptive gripper
 * (e.g. Robotiq 2F-85): 85 mm stroke. All lengths in metres. */
struct GripperModel
{
  float max_opening = 0.085f;  ///< widest distance between the finger pads, > 0
  float finger_depth = 0.04f;  ///< finger length from palm to tip: how deep it can reach, > 0
  float finger_width = 0.02f;  ///< finger extent along the grasp axis, > 0
  float palm_width = 0.12f;    ///< palm extent along the closing direction, >= max_opening
  float palm_depth = 0.06f;    ///< palm extent along the approach, > 0

  /** Throws ParameterError naming the field out of range. */
  void
  validate() const;
};

}  // namespace pcl_grasp
