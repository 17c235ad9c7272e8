#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/grasping/grasp.h>

#include <cmath>

namespace pcl_grasp
{
namespace
{
bool
usable(const Eigen::Vector3f& v)
{
  return v.allFinite() && v.norm() > 0.f;
}
}  // namespace

Eigen::Matrix3f
Grasp::makeFrame(const Eigen::Vector3f& approach, const Eigen::Vector3f& closing)
{
  if (!usable(approach))
    throw InputError("Grasp::makeFrame: the approach direction is zero or not finite");
  if (!usable(closing))
    throw InputError("Grasp::makeFrame: the closing direction is zero or not finite");
  const Eigen::Vector3f a = approach.normalized();
  const Eigen::Vector3f c0 = closing.normalized();
  Eigen::Vector3f c = c0 - a.dot(c0) * a;
  // 1e-4: closer than about 0.6 degrees to parallel the orthogonal part is mostly rounding.
  if (!(c.norm() > 1e-4f))
    throw InputError("Grasp::makeFrame: the approach and closing directions are parallel");
  c.normalize();
  Eigen::Matrix3f frame;
  frame.col(0) = a;
  frame.col(1) = c;
  frame.col(2) = a.cross(c);
  return frame;
}

Grasp
Grasp::transformed(const Eigen::Affine3f& transform) const
{
  Grasp result = *this;
  result.position = transform * position;
  // A rigid transform's linear part is its rotation; re-orthonormalising guards against a
  // slightly scaled float matrix drifting the frame off det = 1.
  const Eigen::Matrix3f rotated = transform.linear() * frame;
  result.frame = makeFrame(rotated.col(0), rotated.col(1));
  return result;
}

}  // namespace pcl_grasp
