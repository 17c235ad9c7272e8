#include <pcl_grasp_ros/grasp_markers.h>
#include <pcl_grasp_ros/object_grasp_messages.h>

#include <pcl_grasp/grasping/gripper_shape.h>

#include <gtest/gtest.h>

#include <map>
#include <string>

namespace
{
using namespace pcl_grasp_ros;
using visualization_msgs::Marker;

pcl_grasp_msgs::ObjectGraspArray
twoObjects()
{
  pcl_grasp_msgs::ObjectGraspArray objects;
  objects.header.frame_id = "camera";
  objects.header.stamp = ros::Time(7, 0);
  pcl_grasp_msgs::ObjectGrasp mug;
  mug.id = 0;
  mug.object_class = "mug";
  mug.labels = {"bottle", "plate", "mug"};
  mug.margins = {-0.9, -1.2, 0.834};
  mug.has_grasp = true;
  pcl_grasp::Grasp grasp;
  grasp.position = Eigen::Vector3f(0.f, 0.f, 1.f);
  grasp.frame = pcl_grasp::Grasp::makeFrame(Eigen::Vector3f::UnitZ(), Eigen::Vector3f::UnitX());
  grasp.width = 0.06f;
  mug.grasp_pose = graspPose(grasp);
  mug.width = 0.06f;
  mug.feasible = false;
  mug.box_pose.orientation.w = 1.0;
  mug.box_pose.position.z = 1.02;
  mug.box_size.x = mug.box_size.y = 0.1;
  mug.box_size.z = 0.12;
  pcl_grasp_msgs::ObjectGrasp failed;
  failed.id = 1;
  failed.error = "too few points";
  failed.box_pose.orientation.w = 1.0;
  objects.objects = {mug, failed};
  return objects;
}

TEST(GraspMarkers, ClearFirstThenABoxAndLabelPerObjectAndTheGripperOfEachGrasp)
{
  const auto objects = twoObjects();
  const pcl_grasp::GripperModel gripper;
  const auto markers = graspMarkers(objects, gripper).markers;
  ASSERT_FALSE(markers.empty());
  EXPECT_EQ(markers[0].action, Marker::DELETEALL);
  std::map<std::string, int> per_namespace;
  for (const auto& m : markers) {
    EXPECT_EQ(m.header.frame_id, "camera");
    EXPECT_EQ(m.header.stamp, ros::Time(7, 0));
    if (m.action == Marker::ADD)
      ++per_namespace[m.ns];
  }
  EXPECT_EQ(per_namespace["boxes"], 2);
  EXPECT_EQ(per_namespace["labels"], 2);
  EXPECT_EQ(per_namespace["gripper"], 3);  // two fingers and the palm of the one grasp
  EXPECT_EQ(per_namespace["approach"], 1);

  // The fingers and the palm stand where GripperShape puts them; red: the grasp is infeasible.
  pcl_grasp::Grasp grasp;
  grasp.position = Eigen::Vector3f(0.f, 0.f, 1.f);
  grasp.frame = pcl_grasp::Grasp::makeFrame(Eigen::Vector3f::UnitZ(), Eigen::Vector3f::UnitX());
  grasp.width = 0.06f;
  const auto shape = pcl_grasp::GripperShape::fromGrasp(grasp, gripper);
  for (const auto& m : markers) {
    if (m.ns == "gripper" && m.id == 2) {
      EXPECT_NEAR(m.pose.position.z, shape.palm.centre.z(), 1e-6);
      EXPECT_NEAR(m.scale.y, 2 * shape.palm.half_extents.y(), 1e-6);
      EXPECT_GT(m.color.r, m.color.b);
    }
    if (m.ns == "approach") {
      ASSERT_EQ(m.points.size(), 2u);
      EXPECT_NEAR(m.points[1].z, shape.arrow_end.z(), 1e-6);
    }
    if (m.ns == "labels" && m.id == 0) {
      EXPECT_EQ(m.text, "0 mug +0.83");
      EXPECT_GT(m.pose.position.z, 1.02 + 0.06);  // above the box's top
    }
    if (m.ns == "labels" && m.id == 1)
      EXPECT_EQ(m.text, "1 error");
    if (m.ns == "boxes" && m.id == 1)
      EXPECT_GT(m.scale.x, 0.0);  // a zero box keeps a sliver RViz can draw
  }
}

}  // namespace
