#include <pcl_grasp_ros/object_grasp_messages.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

namespace
{
using namespace pcl_grasp_ros;

Eigen::Matrix3d
rotationOf(const geometry_msgs::Pose& pose)
{
  return poseTransform(pose).linear();
}

/** A grasp approaching along +X of the camera, closing along -Z, at (0.1, 0.2, 0.9). */
pcl_grasp::Grasp
sideGrasp()
{
  pcl_grasp::Grasp grasp;
  grasp.position = Eigen::Vector3f(0.1f, 0.2f, 0.9f);
  grasp.frame = pcl_grasp::Grasp::makeFrame(Eigen::Vector3f::UnitX(), -Eigen::Vector3f::UnitZ());
  grasp.width = 0.07f;
  grasp.score = 0.8f;
  grasp.strategy = "bottle_side";
  grasp.object_class = "bottle";
  return grasp;
}

pcl_grasp::SceneResult
twoObjectResult()
{
  pcl_grasp::SceneResult result;
  result.table.found = true;
  result.table.coefficients = Eigen::Vector4f(0.f, -0.8f, -0.6f, 0.9f);
  result.warnings = {"1 object left out"};
  result.timings_ms = {{"table", 3.0}, {"total", 12.5}};
  pcl_grasp::SceneObjectResult first;
  first.id = 0;
  first.classified = true;
  first.result.label = "bottle";
  first.result.classes = {"bottle", "plate", "mug"};
  first.result.margins = {0.7, -1.1, -0.4};
  first.result.warnings = {"a warning"};
  first.result.filtered_points = 321;
  first.grasp = sideGrasp();
  first.has_grasp = true;
  first.segment.indices = {4, 5, 6};
  first.segment.centroid = Eigen::Vector3f(0.1f, 0.2f, 0.95f);
  first.segment.box.centre = Eigen::Vector3f(0.1f, 0.2f, 0.96f);
  first.segment.box.half_extents = Eigen::Vector3f(0.03f, 0.04f, 0.1f);
  pcl_grasp::SceneObjectResult second;
  second.id = 1;
  second.classified = false;
  second.error = "Pipeline: too few points";
  result.objects = {first, second};
  return result;
}

TEST(ObjectGraspMessages, PoseAxesAreApproachClosingAndTheirCross)
{
  const pcl_grasp::Grasp grasp = sideGrasp();
  const geometry_msgs::Pose pose = graspPose(grasp);
  EXPECT_DOUBLE_EQ(pose.position.x, 0.1f);
  EXPECT_DOUBLE_EQ(pose.position.z, 0.9f);
  const Eigen::Matrix3d r = rotationOf(pose);
  EXPECT_TRUE(r.col(0).isApprox(Eigen::Vector3d::UnitX(), 1e-9)) << r;
  EXPECT_TRUE(r.col(1).isApprox(-Eigen::Vector3d::UnitZ(), 1e-9)) << r;
  EXPECT_TRUE(r.col(2).isApprox(Eigen::Vector3d::UnitY(), 1e-9)) << r;  // x cross -z = +y
  EXPECT_NEAR(std::hypot(std::hypot(pose.orientation.x, pose.orientation.y),
                         std::hypot(pose.orientation.z, pose.orientation.w)),
              1.0, 1e-12);
}

TEST(ObjectGraspMessages, SceneResultFieldsGoWhereTheMessageSays)
{
  std_msgs::Header header;
  header.frame_id = "camera";
  header.stamp = ros::Time(5, 6);
  const auto message = sceneMessage(twoObjectResult(), header);
  EXPECT_EQ(message.header.frame_id, "camera");
  EXPECT_EQ(message.header.stamp, ros::Time(5, 6));
  EXPECT_TRUE(message.table_found);
  EXPECT_DOUBLE_EQ(message.table_coefficients[1], -0.8f);
  EXPECT_DOUBLE_EQ(message.table_coefficients[3], 0.9f);
  EXPECT_EQ(message.warnings, std::vector<std::string>{"1 object left out"});
  EXPECT_DOUBLE_EQ(message.pipeline_ms, 12.5);
  ASSERT_EQ(message.objects.size(), 2u);

  const auto& bottle = message.objects[0];
  EXPECT_EQ(bottle.id, 0);
  EXPECT_EQ(bottle.object_class, "bottle");
  EXPECT_EQ(bottle.labels, (std::vector<std::string>{"bottle", "plate", "mug"}));
  EXPECT_EQ(bottle.margins, (std::vector<double>{0.7, -1.1, -0.4}));
  EXPECT_TRUE(bottle.has_grasp);
  EXPECT_FLOAT_EQ(bottle.width, 0.07f);
  EXPECT_EQ(bottle.strategy, "bottle_side");
  EXPECT_TRUE(bottle.feasible);
  EXPECT_EQ(bottle.warnings, std::vector<std::string>{"a warning"});
  EXPECT_DOUBLE_EQ(bottle.centroid.z, 0.95f);
  EXPECT_DOUBLE_EQ(bottle.box_pose.position.z, 0.96f);
  EXPECT_DOUBLE_EQ(bottle.box_size.x, 2.0 * 0.03f);
  EXPECT_DOUBLE_EQ(bottle.box_size.z, 2.0 * 0.1f);
  EXPECT_EQ(bottle.points, 3u);
  EXPECT_EQ(bottle.filtered_points, 321u);
  EXPECT_TRUE(bottle.error.empty());

  const auto& failed = message.objects[1];
  EXPECT_EQ(failed.id, 1);
  EXPECT_TRUE(failed.object_class.empty());
  EXPECT_FALSE(failed.has_grasp);
  EXPECT_EQ(failed.error, "Pipeline: too few points");
  EXPECT_DOUBLE_EQ(failed.grasp_pose.orientation.w, 1.0);  // a valid identity, not all zeros
}

TEST(ObjectGraspMessages, PoseArrayHoldsTheFeasibleGraspsOnly)
{
  auto result = twoObjectResult();
  result.objects.push_back(result.objects[0]);
  result.objects.back().id = 2;
  result.objects.back().grasp.feasible = false;
  const auto message = sceneMessage(result, std_msgs::Header());
  const geometry_msgs::PoseArray poses = graspPoses(message);
  ASSERT_EQ(poses.poses.size(), 1u);
  EXPECT_DOUBLE_EQ(poses.poses[0].position.y, 0.2f);
}

TEST(ObjectGraspMessages, TransformMovesPosesPointsAndThePlaneAlike)
{
  std_msgs::Header header;
  header.frame_id = "camera";
  auto message = sceneMessage(twoObjectResult(), header);
  const auto original = message;
  Eigen::Isometry3d camera_to_base = Eigen::Isometry3d::Identity();
  camera_to_base.linear() =
      Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix() *
      Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();
  camera_to_base.translation() = Eigen::Vector3d(0.5, -0.2, 1.1);
  transformObjects(message, camera_to_base, "base_link");
  EXPECT_EQ(message.header.frame_id, "base_link");

  const auto& before = original.objects[0];
  const auto& after = message.objects[0];
  const Eigen::Isometry3d expected = camera_to_base * poseTransform(before.grasp_pose);
  EXPECT_TRUE(poseTransform(after.grasp_pose).matrix().isApprox(expected.matrix(), 1e-9));
  const Eigen::Vector3d centroid = camera_to_base * Eigen::Vector3d(before.centroid.x,
                                                                    before.centroid.y,
                                                                    before.centroid.z);
  EXPECT_NEAR(after.centroid.x, centroid.x(), 1e-12);
  EXPECT_NEAR(after.centroid.z, centroid.z(), 1e-12);
  EXPECT_TRUE(poseTransform(after.box_pose)
                  .matrix()
                  .isApprox((camera_to_base * poseTransform(before.box_pose)).matrix(), 1e-9));

  // A point on the table stays on it, at the same height: n.p + d is invariant.
  const Eigen::Vector4d plane_before(original.table_coefficients.data());
  const Eigen::Vector4d plane_after(message.table_coefficients.data());
  for (const Eigen::Vector3d p : {Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector3d(-1, 2, 0.5)}) {
    const double height_before = plane_before.head<3>().dot(p) + plane_before[3];
    const Eigen::Vector3d q = camera_to_base * p;
    EXPECT_NEAR(plane_after.head<3>().dot(q) + plane_after[3], height_before, 1e-9);
  }
}

TEST(ObjectGraspMessages, ObjectModeBoxIsTheAlignedBoundsMappedBack)
{
  pcl_grasp::PipelineResult result;
  result.label = "mug";
  auto aligned = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  aligned->push_back(pcl::PointXYZ(-0.04f, -0.02f, 0.f));
  aligned->push_back(pcl::PointXYZ(0.04f, 0.02f, 0.1f));
  result.aligned_cloud = aligned;
  // The input frame is the aligned one turned a quarter about X and moved.
  Eigen::Affine3f aligned_to_input = Eigen::Affine3f::Identity();
  aligned_to_input.linear() = Eigen::AngleAxisf(float(M_PI / 2), Eigen::Vector3f::UnitX()).toRotationMatrix();
  aligned_to_input.translation() = Eigen::Vector3f(0.f, 0.1f, 0.8f);
  result.input_to_aligned = aligned_to_input.inverse();
  const pcl_grasp::OrientedBox box = alignedBoundingBox(result);
  EXPECT_TRUE(box.half_extents.isApprox(Eigen::Vector3f(0.04f, 0.02f, 0.05f), 1e-6f));
  EXPECT_TRUE(box.centre.isApprox(aligned_to_input * Eigen::Vector3f(0.f, 0.f, 0.05f), 1e-6f));
  EXPECT_TRUE(box.rotation.isApprox(aligned_to_input.linear(), 1e-6f));

  pcl::PointCloud<pcl::PointXYZ> input;
  input.push_back(pcl::PointXYZ(1.f, 2.f, 3.f));
  input.push_back(pcl::PointXYZ(std::nanf(""), 0.f, 0.f));
  input.push_back(pcl::PointXYZ(3.f, 2.f, 1.f));
  const auto message = objectMessage(result, input, std_msgs::Header());
  ASSERT_EQ(message.objects.size(), 1u);
  EXPECT_FALSE(message.table_found);
  EXPECT_EQ(message.objects[0].object_class, "mug");
  EXPECT_EQ(message.objects[0].points, 2u);
  EXPECT_DOUBLE_EQ(message.objects[0].centroid.x, 2.0);
  EXPECT_DOUBLE_EQ(message.objects[0].centroid.z, 2.0);
}

}  // namespace
