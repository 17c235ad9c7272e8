// The ROS tests' client (test/ros/CMakeLists.txt runs it through ros/scripts/rosmaster_session.py,
// against a real rosmaster and a real pcl_grasp_node or GraspNodelet): publishes frames the
// project generates, and checks what the node publishes against the library's own result for the
// same frame, computed here with the node's own parameters (read from the same master).
//
//   pcl_grasp_ros_node_client [gtest options] [--node=/pcl_grasp_node]

#include "node_connection.h"
#include "ros_test_frames.h"

#include <pcl_grasp_ros/grasp_node_parameters.h>
#include <pcl_grasp_ros/object_grasp_messages.h>

#include <pcl_grasp/io/scene_loader.h>
#include <pcl_grasp/pipeline/pipeline.h>
#include <pcl_grasp/pipeline/scene_pipeline.h>

#include <geometry_msgs/TransformStamped.h>
#include <pcl/common/io.h>
#include <pcl/common/transforms.h>
#include <pcl_conversions/pcl_conversions.h>
#include <rosbag/bag.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <vector>

extern char** environ;

namespace
{
using pcl_grasp_ros_test::NodeConnection;
using XYZCloud = pcl::PointCloud<pcl::PointXYZ>;
namespace fs = std::filesystem;

std::string g_node = "/pcl_grasp_node";
// A wait's deadline: generous for a sanitizer build on a loaded machine (a result takes well under
// a second in Release), never reached when green; the session stops the client at 240 s anyway.
constexpr double kWaitS = 120.0;

pcl_grasp_ros::GraspNodeParameters
nodeParameters()
{
  return pcl_grasp_ros::GraspNodeParameters::read(ros::NodeHandle(g_node));
}

/** The library's own result for a frame, with the node's parameters (and the table's up in the
 * frame, when the node gets it from ~up_frame). */
pcl_grasp::SceneResult
librarySceneResult(const XYZCloud::Ptr& cloud,
                   const std::optional<Eigen::Vector3f>& up = std::nullopt)
{
  pcl_grasp::ScenePipeline<pcl::PointXYZ> pipeline(nodeParameters().pipelineConfig());
  if (up) {
    pcl_grasp::SceneConfig scene = pipeline.getSceneConfig();
    scene.table.expected_up = *up;
    pipeline.setSceneConfig(scene);
  }
  return pipeline.run(cloud);
}

sensor_msgs::PointCloud2
messageOf(const XYZCloud& cloud, const std::string& frame, const ros::Time& stamp)
{
  sensor_msgs::PointCloud2 message;
  pcl::toROSMsg(cloud, message);
  message.header.frame_id = frame;
  message.header.stamp = stamp;
  return message;
}

/** A transform as the node gets it from tf2 (the quaternion normalised). */
Eigen::Isometry3d
poseTransformOf(const geometry_msgs::Transform& t)
{
  geometry_msgs::Pose pose;
  pose.position.x = t.translation.x;
  pose.position.y = t.translation.y;
  pose.position.z = t.translation.z;
  pose.orientation = t.rotation;
  return pcl_grasp_ros::poseTransform(pose);
}

/** A stamp no other message of the test has. */
ros::Time
stampNumber(int k)
{
  return ros::Time(1000 + k, 250000000);
}

void
expectRotation(const geometry_msgs::Pose& pose, const Eigen::Matrix3f& frame, const char* what)
{
  const Eigen::Matrix3d r = pcl_grasp_ros::poseTransform(pose).linear();
  for (int c = 0; c < 3; ++c)
    EXPECT_LT((r.col(c) - frame.col(c).cast<double>()).norm(), 1e-6)
        << what << " column " << c << ":\n" << r << "\nexpected\n" << frame;
}

void
expectPosition(const geometry_msgs::Point& p, const Eigen::Vector3f& expected, const char* what)
{
  EXPECT_EQ(p.x, double(expected.x())) << what;
  EXPECT_EQ(p.y, double(expected.y())) << what;
  EXPECT_EQ(p.z, double(expected.z())) << what;
}

/** The message says what the library found: every object's class, margins, grasp (position to
 * the bit, axes x = approach, y = closing), box and points, and the table. */
void
expectSceneMatches(const pcl_grasp_msgs::ObjectGraspArray& message,
                   const pcl_grasp::SceneResult& expected)
{
  EXPECT_EQ(message.table_found, expected.table.found);
  if (expected.table.found)
    for (int i = 0; i < 4; ++i)
      EXPECT_EQ(message.table_coefficients[i], double(expected.table.coefficients[i])) << i;
  EXPECT_EQ(message.warnings, expected.warnings);
  ASSERT_EQ(message.objects.size(), expected.objects.size());
  for (std::size_t i = 0; i < expected.objects.size(); ++i) {
    SCOPED_TRACE("object " + std::to_string(i));
    const auto& got = message.objects[i];
    const auto& want = expected.objects[i];
    EXPECT_EQ(got.id, want.id);
    EXPECT_EQ(got.error, want.error);
    if (want.classified) {
      EXPECT_EQ(got.object_class, want.result.label);
      EXPECT_EQ(got.rejected, want.result.rejected);
      EXPECT_EQ(got.labels, want.result.classes);
      EXPECT_EQ(got.margins, want.result.margins);
      EXPECT_EQ(got.probabilities, want.result.probabilities);
      EXPECT_EQ(got.warnings, want.result.warnings);
      EXPECT_EQ(got.filtered_points, want.result.filtered_points);
    }
    ASSERT_EQ(got.has_grasp, want.has_grasp);
    if (want.has_grasp) {
      expectPosition(got.grasp_pose.position, want.grasp.position, "grasp position");
      expectRotation(got.grasp_pose, want.grasp.frame, "grasp axes");
      EXPECT_EQ(got.width, want.grasp.width);
      EXPECT_EQ(got.score, want.grasp.score);
      EXPECT_EQ(got.strategy, want.grasp.strategy);
      EXPECT_EQ(got.feasible, want.grasp.feasible);
    }
    expectPosition(got.centroid, want.segment.centroid, "centroid");
    expectPosition(got.box_pose.position, want.segment.box.centre, "box centre");
    expectRotation(got.box_pose, want.segment.box.rotation, "box axes");
    EXPECT_EQ(got.box_size.x, 2.0 * want.segment.box.half_extents.x());
    EXPECT_EQ(got.box_size.z, 2.0 * want.segment.box.half_extents.z());
    EXPECT_EQ(got.points, want.segment.indices.size());
  }
}

/** Sanity of the frame itself: a test that compares two empty results proves nothing. */
void
expectObjectsFound(const pcl_grasp::SceneResult& result, std::size_t at_least)
{
  ASSERT_TRUE(result.table.found) << result.table.problem;
  std::size_t with_grasp = 0;
  for (const auto& object : result.objects)
    with_grasp += object.has_grasp;
  ASSERT_GE(result.objects.size(), at_least);
  ASSERT_GE(with_grasp, 1u);
}

void
expectDoublesNear(const pcl_grasp_msgs::ObjectGraspArray& got,
                  const pcl_grasp_msgs::ObjectGraspArray& want, double tolerance)
{
  EXPECT_EQ(got.header.frame_id, want.header.frame_id);
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(got.table_coefficients[i], want.table_coefficients[i], tolerance);
  ASSERT_EQ(got.objects.size(), want.objects.size());
  for (std::size_t i = 0; i < got.objects.size(); ++i) {
    const auto& a = got.objects[i];
    const auto& b = want.objects[i];
    EXPECT_EQ(a.object_class, b.object_class);
    EXPECT_TRUE(pcl_grasp_ros::poseTransform(a.grasp_pose)
                    .matrix()
                    .isApprox(pcl_grasp_ros::poseTransform(b.grasp_pose).matrix(), tolerance))
        << i;
    EXPECT_NEAR(a.centroid.x, b.centroid.x, tolerance);
    EXPECT_NEAR(a.centroid.y, b.centroid.y, tolerance);
    EXPECT_NEAR(a.centroid.z, b.centroid.z, tolerance);
  }
}

// ---------------------------------------------------------------------------------------------

TEST(Scene, OrganizedFrameMatchesLibrary)
{
  NodeConnection node(g_node);
  ASSERT_TRUE(node.connect(kWaitS));
  const auto scene = pcl_grasp_ros_test::tabletopScene();
  const XYZCloud::Ptr cloud = pcl_grasp_ros_test::xyzOf(*scene.cloud);
  const auto expected = librarySceneResult(cloud);
  expectObjectsFound(expected, 2);

  const ros::Time stamp = stampNumber(1);
  node.publish(messageOf(*cloud, "camera_optical", stamp));
  const auto objects = node.waitObjects(stamp, kWaitS);
  ASSERT_TRUE(objects) << "no objects for the frame";
  EXPECT_EQ(objects->header.frame_id, "camera_optical");
  EXPECT_EQ(objects->header.stamp, stamp);
  expectSceneMatches(*objects, expected);
  EXPECT_GT(objects->pipeline_ms, 0.0);
  EXPECT_GE(objects->callback_ms, objects->pipeline_ms);

  // The pose array: the feasible grasps, the objects' poses; the markers: one box per object.
  const auto grasps = node.waitGrasps(stamp, kWaitS);
  ASSERT_TRUE(grasps);
  EXPECT_EQ(grasps->header.frame_id, "camera_optical");
  std::size_t feasible = 0;
  for (const auto& object : objects->objects)
    if (object.has_grasp && object.feasible) {
      ASSERT_LT(feasible, grasps->poses.size());
      EXPECT_EQ(grasps->poses[feasible].position.x, object.grasp_pose.position.x);
      ++feasible;
    }
  EXPECT_EQ(grasps->poses.size(), feasible);
  const auto markers = node.waitMarkers(stamp, kWaitS);
  ASSERT_TRUE(markers);
  std::size_t boxes = 0;
  for (const auto& marker : markers->markers)
    boxes += marker.ns == "boxes";
  EXPECT_EQ(boxes, objects->objects.size());
}

/** A real Kinect frame of $DATASET_DIR/scenes (default: ../shared/datasets next to the source
 * tree, as bench_scene finds them); empty where the datasets are not (CI has none). */
fs::path
realFramePath(const std::string& name)
{
  const char* dataset = std::getenv("DATASET_DIR");
  return fs::path(dataset && *dataset ? dataset : PCL_GRASP_SOURCE_DIR "/../shared/datasets") /
         "scenes" / name;
}

TEST(Scene, RealKinectFrameMatchesLibrary)
{
  const fs::path path = realFramePath("learn_learn33.pcd");
  std::error_code error;
  if (!fs::is_regular_file(path, error))
    GTEST_SKIP() << "no real frame at " << path.string()
                 << " (set DATASET_DIR to the datasets folder)";
  NodeConnection node(g_node);
  ASSERT_TRUE(node.connect(kWaitS));
  // As a Kinect's driver publishes it: organized 640 x 480, x y z rgb, NaN where nothing was
  // measured, in the camera's optical frame (the file's VIEWPOINT is the identity).
  const auto frame = pcl_grasp::io::loadScene(path.string());
  ASSERT_EQ(frame->width, 640u);
  ASSERT_EQ(frame->height, 480u);
  pcl::PointCloud<pcl::PointXYZRGB> coloured;
  pcl::copyPointCloud(*frame, coloured);
  auto cloud = std::make_shared<XYZCloud>();
  pcl::copyPointCloud(*frame, *cloud);
  const auto expected = librarySceneResult(cloud);
  expectObjectsFound(expected, 2);

  sensor_msgs::PointCloud2 message;
  pcl::toROSMsg(coloured, message);
  message.header.frame_id = "camera_rgb_optical_frame";
  message.header.stamp = stampNumber(5);
  node.publish(message);
  const auto objects = node.waitObjects(message.header.stamp, kWaitS);
  ASSERT_TRUE(objects) << "no objects for the frame";
  EXPECT_EQ(objects->header.frame_id, "camera_rgb_optical_frame");
  EXPECT_EQ(objects->header.stamp, message.header.stamp);
  expectSceneMatches(*objects, expected);
}

TEST(Scene, ConfigAndModelParametersAreUsed)
{
  // Node parameters: config test/ros/coarse_scene.yaml (a 6 mm voxel grid for the objects, no
  // bundle next to it), model models/default.
  NodeConnection node(g_node);
  ASSERT_TRUE(node.connect(kWaitS));
  const auto parameters = nodeParameters();
  ASSERT_EQ(fs::path(parameters.config_path).filename(), "coarse_scene.yaml");
  ASSERT_EQ(fs::path(parameters.model_folder).filename(), "default");
  const auto scene = pcl_grasp_ros_test::tabletopScene();
  const XYZCloud::Ptr cloud = pcl_grasp_ros_test::xyzOf(*scene.cloud);
  const auto expected = librarySceneResult(cloud);
  expectObjectsFound(expected, 2);
  // The configuration makes a difference: the shipped one (3 mm grid and outlier stage) keeps
  // another number of points of each object than the 6 mm grid alone.
  const auto shipped =
      pcl_grasp::ScenePipeline<pcl::PointXYZ>(pcl_grasp::loadPipelineConfig(
                                                  pcl_grasp::defaultConfigPath()))
          .run(cloud);
  ASSERT_EQ(shipped.objects.size(), expected.objects.size());
  for (std::size_t i = 0; i < expected.objects.size(); ++i)
    EXPECT_NE(shipped.objects[i].result.filtered_points, expected.objects[i].result.filtered_points)
        << "object " << i;

  const ros::Time stamp = stampNumber(6);
  node.publish(messageOf(*cloud, "camera_optical", stamp));
  const auto objects = node.waitObjects(stamp, kWaitS);
  ASSERT_TRUE(objects);
  expectSceneMatches(*objects, expected);
}

TEST(Scene, ColouredUnorganizedFrameMatchesLibrary)
{
  NodeConnection node(g_node);
  ASSERT_TRUE(node.connect(kWaitS));
  const auto scene = pcl_grasp_ros_test::tabletopScene();
  const auto coloured = pcl_grasp_ros_test::unorganizedColouredOf(*scene.cloud);
  auto cloud = std::make_shared<XYZCloud>();
  pcl::copyPointCloud(*coloured, *cloud);
  const auto expected = librarySceneResult(cloud);
  expectObjectsFound(expected, 2);
  EXPECT_FALSE(expected.organized);

  sensor_msgs::PointCloud2 message;
  pcl::toROSMsg(*coloured, message);  // x, y, z, rgb: 32-byte points
  message.header.frame_id = "camera_optical";
  message.header.stamp = stampNumber(2);
  node.publish(message);
  const auto objects = node.waitObjects(message.header.stamp, kWaitS);
  ASSERT_TRUE(objects);
  expectSceneMatches(*objects, expected);
}

TEST(Scene, ResultsInTargetFrameAndCameraFromTf)
{
  // Node parameters: target_frame base_link, camera_frame camera_optical, up_frame base_link (the
  // table's up is the base's +Z, in whichever frame the cloud comes).
  NodeConnection node(g_node);
  ASSERT_TRUE(node.connect(kWaitS));
  const auto parameters = nodeParameters();
  ASSERT_EQ(parameters.target_frame, "base_link");
  ASSERT_EQ(parameters.camera_frame, "camera_optical");
  ASSERT_EQ(parameters.up_frame, "base_link");

  // The camera 1.2 m above the base, looking forward and down (optical: z forward, y down).
  Eigen::Isometry3d camera_to_base = Eigen::Isometry3d::Identity();
  camera_to_base.linear() =
      (Eigen::AngleAxisd(-M_PI / 2 - 0.6, Eigen::Vector3d::UnitX()) *
       Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()))
          .toRotationMatrix();
  camera_to_base.translation() = Eigen::Vector3d(0.3, -0.1, 1.2);
  tf2_ros::StaticTransformBroadcaster broadcaster;
  geometry_msgs::TransformStamped transform;
  transform.header.frame_id = "base_link";
  transform.child_frame_id = "camera_optical";
  const Eigen::Quaterniond q(camera_to_base.linear());
  transform.transform.rotation.x = q.x();
  transform.transform.rotation.y = q.y();
  transform.transform.rotation.z = q.z();
  transform.transform.rotation.w = q.w();
  transform.transform.translation.x = camera_to_base.translation().x();
  transform.transform.translation.y = camera_to_base.translation().y();
  transform.transform.translation.z = camera_to_base.translation().z();
  broadcaster.sendTransform(transform);

  const auto scene = pcl_grasp_ros_test::tabletopScene();
  const XYZCloud::Ptr cloud = pcl_grasp_ros_test::xyzOf(*scene.cloud);
  const Eigen::Isometry3d camera_from_base = poseTransformOf(transform.transform).inverse();
  const auto expected = librarySceneResult(
      cloud, pcl_grasp_ros::upInCloudFrame(camera_from_base, Eigen::Vector3f::UnitZ()));
  expectObjectsFound(expected, 2);

  // A: the cloud in the camera's frame; the results come transformed into base_link.
  std_msgs::Header header;
  header.frame_id = "camera_optical";
  header.stamp = stampNumber(3);
  node.publish(messageOf(*cloud, header.frame_id, header.stamp));
  const auto in_base = node.waitObjects(header.stamp, kWaitS);
  ASSERT_TRUE(in_base);
  auto want = pcl_grasp_ros::sceneMessage(expected, header);
  pcl_grasp_ros::transformObjects(want, poseTransformOf(transform.transform), "base_link");
  expectDoublesNear(*in_base, want, 1e-9);
  const auto grasps = node.waitGrasps(header.stamp, kWaitS);
  ASSERT_TRUE(grasps);
  EXPECT_EQ(grasps->header.frame_id, "base_link");

  // B: the cloud already in base_link; the camera's pose (for the table's normals, the objects'
  // frames and the grasps' side) comes from tf, as the library is told it through sensor_origin_
  // and sensor_orientation_.
  auto moved = std::make_shared<XYZCloud>();
  pcl::transformPointCloud(*cloud, *moved, Eigen::Affine3f(camera_to_base.cast<float>().matrix()));
  pcl_grasp_ros::setSensorPose(*moved, poseTransformOf(transform.transform));
  const auto expected_moved = librarySceneResult(moved, Eigen::Vector3f::UnitZ());
  expectObjectsFound(expected_moved, 2);
  const ros::Time stamp = stampNumber(4);
  node.publish(messageOf(*moved, "base_link", stamp));
  const auto direct = node.waitObjects(stamp, kWaitS);
  ASSERT_TRUE(direct);
  EXPECT_EQ(direct->header.frame_id, "base_link");
  expectSceneMatches(*direct, expected_moved);
}

TEST(Object, SegmentedObjectMatchesLibrary)
{
  // Node parameters: mode object (camera at the cloud frame's origin, up -Y by default).
  // (Read once the node runs: roslaunch sets the parameters just before starting it.)
  NodeConnection node(g_node);
  ASSERT_TRUE(node.connect(kWaitS));
  const auto parameters = nodeParameters();
  ASSERT_EQ(parameters.mode, pcl_grasp_ros::GraspNodeMode::object);
  const auto scene = pcl_grasp_ros_test::tabletopScene();
  for (int label = 1; label <= 3; ++label) {
    SCOPED_TRACE("object " + std::to_string(label));
    const XYZCloud::Ptr cloud = pcl_grasp_ros_test::objectOf(scene, label);
    ASSERT_GT(cloud->size(), 100u);
    pcl_grasp::Pipeline<pcl::PointXYZ> pipeline(parameters.pipelineConfig());
    const pcl_grasp::PipelineResult expected = pipeline.run(cloud, Eigen::Vector3f::Zero());
    ASSERT_TRUE(expected.sensor_origin.has_value());
    EXPECT_TRUE(expected.up.isApprox(-Eigen::Vector3f::UnitY()));

    const ros::Time stamp = stampNumber(10 + label);
    node.publish(messageOf(*cloud, "camera_optical", stamp));
    const auto objects = node.waitObjects(stamp, kWaitS);
    ASSERT_TRUE(objects);
    EXPECT_FALSE(objects->table_found);
    ASSERT_EQ(objects->objects.size(), 1u);
    const auto& got = objects->objects[0];
    EXPECT_EQ(got.object_class, expected.label);
    EXPECT_EQ(got.margins, expected.margins);
    EXPECT_EQ(got.warnings, expected.warnings);
    ASSERT_EQ(got.has_grasp, expected.has_grasp);
    if (expected.has_grasp) {
      expectPosition(got.grasp_pose.position, expected.grasp.position, "grasp position");
      expectRotation(got.grasp_pose, expected.grasp.frame, "grasp axes");
      EXPECT_EQ(got.width, expected.grasp.width);
      EXPECT_EQ(got.strategy, expected.grasp.strategy);
    }
    const pcl_grasp::OrientedBox box = pcl_grasp_ros::alignedBoundingBox(expected);
    expectPosition(got.box_pose.position, box.centre, "box centre");
    EXPECT_EQ(got.points, cloud->size());
  }
}

/** A copy of good with one thing broken. */
struct BadMessage
{
  std::string kind;
  std::string text;  ///< what the error line must say
  sensor_msgs::PointCloud2 message;
};

TEST(Errors, BadMessagesAreReportedAndDropped)
{
  // Node parameters: target_frame base_link (so that an unknown frame is a problem), queue_size
  // 20 (every message is processed, in order), tf_timeout 10 s (the first cloud waits for the
  // transform this test sends; the unknown frame's cloud waits that long once).
  NodeConnection node(g_node);
  ASSERT_TRUE(node.connect(kWaitS));
  ASSERT_TRUE(node.connectLog(kWaitS));
  ASSERT_EQ(nodeParameters().target_frame, "base_link");
  tf2_ros::StaticTransformBroadcaster broadcaster;
  geometry_msgs::TransformStamped transform;
  transform.header.frame_id = "base_link";
  transform.child_frame_id = "camera_optical";
  transform.transform.rotation.w = 1.0;
  broadcaster.sendTransform(transform);

  const auto scene = pcl_grasp_ros_test::tabletopScene();
  const XYZCloud::Ptr cloud = pcl_grasp_ros_test::xyzOf(*scene.cloud);
  const sensor_msgs::PointCloud2 good = messageOf(*cloud, "camera_optical", stampNumber(20));

  std::vector<BadMessage> bad;
  auto add = [&](const std::string& kind, const std::string& text) -> sensor_msgs::PointCloud2& {
    bad.push_back({kind, text, good});
    bad.back().message.header.stamp = stampNumber(21 + static_cast<int>(bad.size()));
    return bad.back().message;
  };
  add("fields", "no 'z' field").fields.pop_back();
  add("point_step", "beyond point_step 8").point_step = 8;
  {
    auto& m = add("row_step", "row_step 100 is less than width");
    m.row_step = 100;
  }
  add("data_size", "data has").data.resize(good.data.size() / 2);
  {
    auto& m = add("empty", "empty cloud");
    m.width = m.height = 0;
    m.row_step = 0;
    m.data.clear();
  }
  {
    XYZCloud nan_cloud(*cloud);
    for (auto& p : nan_cloud)
      p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
    auto& m = add("no_finite_points", "no finite point among");
    m = messageOf(nan_cloud, "camera_optical", m.header.stamp);
  }
  add("frame", "no transform from 'nowhere' to 'base_link'").header.frame_id = "nowhere";
  {
    XYZCloud far(*cloud);
    far[0] = pcl::PointXYZ(1e7f, 0.f, 1.f);  // beyond kMaxCoordinateM: a cloud in the wrong units
    auto& m = add("input", "lies beyond");
    m = messageOf(far, "camera_optical", m.header.stamp);
  }

  // A good cloud first: once it has its result, the node has the transform.
  sensor_msgs::PointCloud2 first = good;
  first.header.stamp = stampNumber(19);
  node.publish(first);
  ASSERT_TRUE(node.waitObjects(first.header.stamp, kWaitS));

  for (const auto& b : bad) {
    SCOPED_TRACE(b.kind);
    node.publish(b.message);
    const auto line = node.waitErrorLog("[" + b.kind + "]", kWaitS);
    ASSERT_TRUE(line) << "no error line of kind " << b.kind;
    EXPECT_NE(line->find(b.text), std::string::npos) << *line;
    EXPECT_NE(line->find("no output for it"), std::string::npos) << *line;
  }
  // The same problem again within the period is not logged again; the next kind is.
  ASSERT_EQ(bad[3].kind, "data_size");
  sensor_msgs::PointCloud2 again = bad[3].message;
  again.header.stamp = stampNumber(40);
  node.publish(again);
  node.publish(again);
  node.publish(good);
  const auto objects = node.waitObjects(good.header.stamp, kWaitS);
  ASSERT_TRUE(objects) << "the node gave nothing for a good cloud after the bad ones";
  EXPECT_EQ(objects->header.frame_id, "base_link");
  EXPECT_FALSE(objects->objects.empty());
  // Logged in the order processed: every line of the bad clouds has arrived before the result.
  EXPECT_EQ(node.errorLogCount("[data_size]"), 1u);
  // Nothing was published for any bad cloud.
  EXPECT_EQ(node.objectStamps(), (std::vector<ros::Time>{first.header.stamp, good.header.stamp}));
}

TEST(Load, OnlyTheLatestCloudWaits)
{
  // Node parameters: target_frame base_link, tf_timeout 600 s. The first cloud's frame has no
  // transform yet: the node waits in that cloud's callback until this test sends it, while 7 more
  // clouds arrive. With ~queue_size 1 only the last of them is still there afterwards.
  NodeConnection node(g_node);
  ASSERT_TRUE(node.connect(kWaitS));
  ASSERT_EQ(nodeParameters().queue_size, 1);
  const auto scene = pcl_grasp_ros_test::tabletopScene();
  const XYZCloud::Ptr cloud = pcl_grasp_ros_test::xyzOf(*scene.cloud);
  const int clouds = 8;
  for (int k = 1; k <= clouds; ++k)
    node.publish(messageOf(*cloud, "late_camera", stampNumber(50 + k)));
  tf2_ros::StaticTransformBroadcaster broadcaster;
  geometry_msgs::TransformStamped transform;
  transform.header.frame_id = "base_link";
  transform.child_frame_id = "late_camera";
  transform.transform.rotation.w = 1.0;
  broadcaster.sendTransform(transform);
  ASSERT_TRUE(node.waitObjects(stampNumber(50 + clouds), kWaitS)) << "the latest cloud was lost";
  const std::vector<ros::Time> stamps = node.objectStamps();
  EXPECT_LT(stamps.size(), std::size_t(clouds)) << "every cloud was processed: they piled up";
  EXPECT_EQ(stamps.front(), stampNumber(51));
  for (std::size_t i = 1; i < stamps.size(); ++i)
    EXPECT_LT(stamps[i - 1], stamps[i]);
}

/** A child process in its own process group, stopped (SIGINT, then SIGKILL) when destroyed. */
class ChildProcess
{
public:
  explicit ChildProcess(const std::vector<std::string>& argv)
  {
    std::vector<char*> args;
    for (const auto& a : argv)
      args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attributes, 0);
    if (posix_spawn(&pid_, args[0], nullptr, &attributes, args.data(), environ) != 0)
      pid_ = -1;
    posix_spawnattr_destroy(&attributes);
  }
  ~ChildProcess()
  {
    if (pid_ <= 0 || exited_)
      return;
    kill(-pid_, SIGINT);
    for (int i = 0; i < 100 && !exited(); ++i)
      usleep(100000);
    if (!exited()) {
      kill(-pid_, SIGKILL);
      waitpid(pid_, &status_, 0);
    }
  }
  bool
  started() const
  {
    return pid_ > 0;
  }
  /** Waits for it to end, at most timeout_s; its exit status, or -1. */
  int
  wait(double timeout_s)
  {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
    while (!exited() && ros::WallTime::now() < deadline)
      usleep(20000);
    return exited_ && WIFEXITED(status_) ? WEXITSTATUS(status_) : -1;
  }

private:
  bool
  exited()
  {
    if (!exited_ && waitpid(pid_, &status_, WNOHANG) == pid_)
      exited_ = true;
    return exited_;
  }
  pid_t pid_ = -1;
  int status_ = 0;
  bool exited_ = false;
};

TEST(Bag, EveryFrameOfAPlayedBagGetsOneResult)
{
  // Node parameters: queue_size 10: a bag is played faster than frames are processed, and every
  // frame is wanted. The bag holds 5 different frames (the objects moved) 0.1 s apart.
  NodeConnection node(g_node);
  ASSERT_TRUE(node.connect(kWaitS));
  const fs::path bag_path = fs::temp_directory_path() /
                            ("pcl_grasp_ros_bag_" + std::to_string(getpid()) + ".bag");
  const int frames = 5;
  std::vector<pcl_grasp::SceneResult> expected;
  std::vector<ros::Time> stamps;
  {
    rosbag::Bag bag(bag_path.string(), rosbag::bagmode::Write);
    for (int k = 0; k < frames; ++k) {
      const auto scene = pcl_grasp_ros_test::tabletopScene(false, 0.03f * k);
      const XYZCloud::Ptr cloud = pcl_grasp_ros_test::xyzOf(*scene.cloud);
      expected.push_back(librarySceneResult(cloud));
      expectObjectsFound(expected.back(), 2);
      stamps.push_back(stampNumber(60 + k));
      bag.write("/points", stamps.back(), messageOf(*cloud, "camera_optical", stamps.back()));
    }
  }
  ChildProcess play({PCL_GRASP_ROSBAG, "play", "--quiet", "--wait-for-subscribers",
                     bag_path.string()});
  ASSERT_TRUE(play.started());
  for (int k = 0; k < frames; ++k) {
    SCOPED_TRACE("frame " + std::to_string(k));
    const auto objects = node.waitObjects(stamps[k], kWaitS);
    ASSERT_TRUE(objects);
    expectSceneMatches(*objects, expected[k]);
  }
  EXPECT_EQ(play.wait(kWaitS), 0) << "rosbag play failed";
  EXPECT_EQ(node.objectStamps(), stamps);  // one result per frame, none twice
  fs::remove(bag_path);
}

}  // namespace

int
main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "pcl_grasp_test_client", ros::init_options::AnonymousName);
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--node=", 0) == 0)
      g_node = arg.substr(7);
  }
  ros::start();
  const int status = RUN_ALL_TESTS();
  ros::shutdown();
  return status;
}
