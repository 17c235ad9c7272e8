#include <pcl_grasp/render/gripper_shape.h>

#include <algorithm>
#include <cmath>

namespace pcl_grasp
{
GripperShape
GripperShape::fromGrasp(const Grasp& grasp, const GripperModel& gripper,
                        const Parameters& parameters)
{
  const Eigen::Matrix3f& frame = grasp.frame;
  const auto at = [&](float x, float y, float z) {
    return Eigen::Vector3f(grasp.position + frame * Eigen::Vector3f(x, y, z));
  };
  const float width = std::isfinite(grasp.width) ? std::max(grasp.width, 0.f) : 0.f;
  const float tip = parameters.fingertip_reach;
  const float root = tip - gripper.finger_depth;

  GripperShape shape;
  for (int i = 0; i < 2; ++i) {
    const float side = i == 0 ? -1.f : 1.f;
    OrientedBox& finger = shape.fingers[i];
    finger.rotation = frame;
    finger.half_extents = {0.5f * gripper.finger_depth, 0.5f * parameters.finger_thickness,
                           0.5f * gripper.finger_width};
    finger.centre = at(0.5f * (tip + root), side * (0.5f * width + 0.5f * parameters.finger_thickness),
                       0.f);
  }
  shape.palm.rotation = frame;
  // At least as wide as the open fingers, so that they always stand on it.
  const float palm_width = std::max(gripper.palm_width, width + 2.f * parameters.finger_thickness);
  shape.palm.half_extents = {0.5f * gripper.palm_depth, 0.5f * palm_width,
                             0.5f * parameters.palm_thickness};
  shape.palm.centre = at(root - 0.5f * gripper.palm_depth, 0.f, 0.f);
  shape.arrow_start = at(root - gripper.palm_depth - parameters.arrow_length, 0.f, 0.f);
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
