#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/segmentation/table_frame.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace
{
using pcl_grasp::TableFrame;

TEST(TableFrame, OriginUnderTheCentroidXFromTheSensor)
{
  // A table z = 0.1 (normal +Z), the object at (1, 2, 0.3), the sensor at (1, 0, 1).
  const TableFrame frame = TableFrame::at({0.f, 0.f, 1.f, -0.1f}, {1.f, 2.f, 0.3f}, {1.f, 0.f, 1.f});
  EXPECT_TRUE(frame.to_cloud.translation().isApprox(Eigen::Vector3f(1.f, 2.f, 0.1f), 1e-6f));
  EXPECT_TRUE(frame.to_cloud.linear().col(0).isApprox(Eigen::Vector3f::UnitY(), 1e-6f));
  EXPECT_TRUE(frame.to_cloud.linear().col(2).isApprox(Eigen::Vector3f::UnitZ(), 1e-6f));
  EXPECT_TRUE(frame.to_cloud.linear().col(1).isApprox(-Eigen::Vector3f::UnitX(), 1e-6f));
  // The sensor 2 m behind along -X, 0.9 m up.
  EXPECT_TRUE(frame.sensor.isApprox(Eigen::Vector3f(-2.f, 0.f, 0.9f), 1e-5f));
  EXPECT_TRUE((frame.from_cloud * frame.to_cloud).matrix().isIdentity(1e-6f));
  EXPECT_NEAR(frame.to_cloud.linear().determinant(), 1.f, 1e-6f);
}

TEST(TableFrame, ATiltedCameraFramePlane)
{
  // A camera-frame table (+Y down): normal (0, -cos a, -sin a), 0.6 m from the camera.
  const float a = 0.6f;
  const Eigen::Vector3f n(0.f, -std::cos(a), -std::sin(a));
  const Eigen::Vector4f plane(n.x(), n.y(), n.z(), 0.6f);
  const Eigen::Vector3f centroid = Eigen::Vector3f(0.1f, 0.f, 0.7f);  // 0.2 m above it
  const TableFrame frame = TableFrame::at(plane, centroid, Eigen::Vector3f::Zero());
  const Eigen::Vector3f origin = frame.to_cloud.translation();
  EXPECT_NEAR(n.dot(origin) + 0.6f, 0.f, 1e-6f);
  EXPECT_TRUE((centroid - origin).normalized().isApprox(n, 1e-5f));
  // The centroid lies straight above the origin; the camera on -X, above the table.
  const Eigen::Vector3f centroid_in_frame = frame.from_cloud * centroid;
  EXPECT_NEAR(centroid_in_frame.x(), 0.f, 1e-5f);
  EXPECT_NEAR(centroid_in_frame.y(), 0.f, 1e-5f);
  EXPECT_LT(frame.sensor.x(), 0.f);
  EXPECT_NEAR(frame.sensor.y(), 0.f, 1e-5f);
  EXPECT_NEAR(frame.sensor.z(), 0.6f, 1e-5f);
}

TEST(TableFrame, SensorStraightAboveTakesTheCloudsX)
{
  const TableFrame frame = TableFrame::at({0.f, 0.f, 2.f, 0.f}, {0.f, 0.f, 0.1f}, {0.f, 0.f, 1.f});
  EXPECT_TRUE(frame.to_cloud.linear().col(0).isApprox(Eigen::Vector3f::UnitX(), 1e-6f));
  EXPECT_TRUE(frame.sensor.isApprox(Eigen::Vector3f(0.f, 0.f, 1.f), 1e-6f));
}

TEST(TableFrame, RejectsNonFiniteInput)
{
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(TableFrame::at({0.f, 0.f, 0.f, 1.f}, {0.f, 0.f, 0.f}, {0.f, 0.f, 1.f}),
               pcl_grasp::InputError);
  EXPECT_THROW(TableFrame::at({0.f, 0.f, 1.f, 0.f}, {nan, 0.f, 0.f}, {0.f, 0.f, 1.f}),
               pcl_grasp::InputError);
  EXPECT_THROW(TableFrame::at({0.f, nan, 1.f, 0.f}, {0.f, 0.f, 0.f}, {0.f, 0.f, 1.f}),
               pcl_grasp::InputError);
}

}  // namespace
