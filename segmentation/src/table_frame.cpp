#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/segmentation/table_frame.h>

namespace pcl_grasp
{
namespace
{
/** v with its component along the unit normal removed, normalised; zero if v is (nearly) along
 * the normal. */
Eigen::Vector3f
alongPlane(const Eigen::Vector3f& v, const Eigen::Vector3f& normal)
{
  const Eigen::Vector3f flat = v - v.dot(normal) * normal;
  return flat.norm() > 1e-6f * std::max(1.f, v.norm()) ? Eigen::Vector3f(flat.normalized())
                                                          : Eigen::Vector3f::Zero();
}
}  // namespace

TableFrame
TableFrame::at(const Eigen::Vector4f& plane, const Eigen::Vector3f& centroid,
               const Eigen::Vector3f& sensor)
{
  if (!plane.allFinite() || !(plane.head<3>().norm() > 0.f))
    throw InputError("TableFrame: the table plane is not finite or has a zero normal");
  if (!centroid.allFinite() || !sensor.allFinite())
    throw InputError("TableFrame: the object's centroid or the sensor position is not finite");
  const float norm = plane.head<3>().norm();
  const Eigen::Vector3f z = plane.head<3>() / norm;
  const float d = plane[3] / norm;
  const Eigen::Vector3f origin = centroid - (z.dot(centroid) + d) * z;
  Eigen::Vector3f x = alongPlane(centroid - sensor, z);
  if (x.isZero())
    x = alongPlane(Eigen::Vector3f::UnitX(), z);
  if (x.isZero())
    x = alongPlane(Eigen::Vector3f::UnitY(), z);
  const Eigen::Vector3f y = z.cross(x);
  TableFrame frame;
  frame.to_cloud.linear() << x, y, z;
  frame.to_cloud.translation() = origin;
  frame.from_cloud = frame.to_cloud.inverse();
  frame.sensor = frame.from_cloud * sensor;
  return frame;
}

}  // namespace pcl_grasp
