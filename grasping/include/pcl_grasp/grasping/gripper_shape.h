#pragma once

#include <pcl_grasp/core/oriented_box.h>
#include <pcl_grasp/grasping/grasp.h>
#include <pcl_grasp/grasping/gripper_model.h>

#include <Eigen/Core>

#include <array>

namespace pcl_grasp
{
/** Where the parallel gripper of a grasp stands, as boxes: the two fingers, the palm behind them,
 * and the approach arrow. fromGrasp gives the gripper closed on the object (for drawing), swept
 * the space it passes through on its way in (for collision checks).
 *
 * In the grasp frame (origin grasp.position, x = approach, y = closing, z = axis), as in
 * GraspQuality: the fingertips end fingertip_reach beyond the gripping point along the approach;
 * each finger spans x in [fingertip_reach - finger_depth, fingertip_reach], |z| <= finger_width /
 * 2, and finger_thickness along y outside its pad, the pads at y = -+width / 2 (finger 0 on the
 * -closing side); the palm is palm_depth long behind the fingers' roots, palm_width along y and
 * palm_thickness along z. The arrow runs from arrow_length behind the palm to the gripping point. */
struct GripperShape
{
  struct Parameters
  {
    float fingertip_reach = 0.01f;   ///< m, as GraspQuality's default
    float finger_thickness = 0.01f;  ///< along the closing direction, m
    float palm_thickness = 0.04f;    ///< along the grasp axis, m
    float arrow_length = 0.03f;      ///< behind the palm, m
    /** swept: how far beyond the finger depth the pre-grasp pose stands back along the approach,
     * m (GraspQuality's approach_margin). */
    float approach_margin = 0.02f;
    /** swept: added to the grasp's width to open the fingers before closing, m (GraspQuality's
     * opening_clearance). */
    float opening_clearance = 0.01f;
  };

  std::array<OrientedBox, 2> fingers;
  OrientedBox palm;
  Eigen::Vector3f arrow_start = Eigen::Vector3f::Zero();
  Eigen::Vector3f arrow_end = Eigen::Vector3f::Zero();

  /** The gripper closed on the object at the grasp (in the grasp's frame and units). A negative or
   * non-finite width is drawn closed (0). */
  static GripperShape
  fromGrasp(const Grasp& grasp, const GripperModel& gripper, const Parameters& parameters);
  static GripperShape
  fromGrasp(const Grasp& grasp, const GripperModel& gripper)
  {
    return fromGrasp(grasp, gripper, Parameters{});
  }

  /** The space the gripper passes through from the pre-grasp pose to the grasp, as GraspQuality's
   * collision check sweeps it: the fingers stand open at min(max_opening, width +
   * opening_clearance) between their pads, and each box reaches back along the approach by
   * finger_depth + approach_margin beyond where it stands at the grasp (a finger then spans x in
   * [fingertip_reach - 2 finger_depth - approach_margin, fingertip_reach]). The arrow runs from the
   * pre-grasp pose's gripping point to the grasp's. */
  static GripperShape
  swept(const Grasp& grasp, const GripperModel& gripper, const Parameters& parameters);
  static GripperShape
  swept(const Grasp& grasp, const GripperModel& gripper)
  {
    return swept(grasp, gripper, Parameters{});
  }

  /** Every corner of the boxes and both arrow ends (for fitting a view). */
  std::array<Eigen::Vector3f, 26>
  extremePoints() const;
};

}  // namespace pcl_grasp
