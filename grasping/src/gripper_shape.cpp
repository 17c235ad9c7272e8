#include <pcl_grasp/grasping/gripper_shape.h>

#include <algorithm>
#include <cmath>

namespace pcl_grasp
{
namespace
{
/** The boxes with the fingers' pads `opening` apart, each box reaching `sweep` further back along
 * the approach than the gripper stands at the grasp. */
GripperShape
shapeAt(const Grasp& grasp, const GripperModel& gripper, const GripperShape::Parameters& parameters,
        float opening, float sweep)
{
  const Eigen::Matrix3f& frame = grasp.frame;
  const auto at = [&](float x, float y, float z) {
    return Eigen::Vector3f(grasp.position + frame * Eigen::Vector3f(x, y, z));
  };
  const float tip = parameters.fingertip_reach;
  const float root = tip - gripper.finger_depth;

  GripperShape shape;
  for (int i = 0; i < 2; ++i) {
    const float side = i == 0 ? -1.f : 1.f;
    OrientedBox& finger = shape.fingers[i];
    finger.rotation = frame;
    finger.half_extents = {0.5f * (gripper.finger_depth + sweep),
                           0.5f * parameters.finger_thickness, 0.5f * gripper.finger_width};
    finger.centre = at(0.5f * (tip + root - sweep),
                       side * (0.5f * opening + 0.5f * parameters.finger_thickness), 0.f);
  }
  shape.palm.rotation = frame;
  // At least as wide as the open fingers, so that they always stand on it.
  const float palm_width =
      std::max(gripper.palm_width, opening + 2.f * parameters.finger_thickness);
  shape.palm.half_extents = {0.5f * (gripper.palm_depth + sweep), 0.5f * palm_width,
                             0.5f * parameters.palm_thickness};
  shape.palm.centre = at(root - 0.5f * (gripper.palm_depth + sweep), 0.f, 0.f);
  return shape;
}
}  // namespace

GripperShape
GripperShape::fromGrasp(const Grasp& grasp, const GripperModel& gripper,
                        const Parameters& parameters)
{
  const float width = std::isfinite(grasp.width) ? std::max(grasp.width, 0.f) : 0.f;
  GripperShape shape = shapeAt(grasp, gripper, parameters, width, 0.f);
  const float root = parameters.fingertip_reach - gripper.finger_depth;
  shape.arrow_start = grasp.position + grasp.frame * Eigen::Vector3f(root - gripper.palm_depth -
                                                                         parameters.arrow_length,
                                                                     0.f, 0.f);
  shape.arrow_end = grasp.position;
  return shape;
}

GripperShape
GripperShape::swept(const Grasp& grasp, const GripperModel& gripper, const Parameters& parameters)
{
  const float width = std::isfinite(grasp.width) ? std::max(grasp.width, 0.f) : 0.f;
  const float opening = std::min(gripper.max_opening, width + parameters.opening_clearance);
  const float sweep = gripper.finger_depth + parameters.approach_margin;
  GripperShape shape = shapeAt(grasp, gripper, parameters, opening, sweep);
  shape.arrow_start = grasp.position - sweep * grasp.approach();
  shape.arrow_end = grasp.position;
  return shape;
}

std::array<Eigen::Vector3f, 26>
GripperShape::extremePoints() const
{
  std::array<Eigen::Vector3f, 26> out;
  std::size_t n = 0;
  for (const OrientedBox* box : {&fingers[0], &fingers[1], &palm})
    for (const auto& corner : box->corners())
      out[n++] = corner;
  out[n++] = arrow_start;
  out[n++] = arrow_end;
  return out;
}

}  // namespace pcl_grasp
