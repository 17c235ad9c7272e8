#pragma once

#include <pcl_grasp_ros/cloud_message_reader.h>
#include <pcl_grasp_ros/error_throttle.h>
#include <pcl_grasp_ros/grasp_markers.h>
#include <pcl_grasp_ros/grasp_node_parameters.h>

#include <pcl_grasp/grasping/gripper_model.h>
#include <pcl_grasp/pipeline/pipeline.h>
#include <pcl_grasp/pipeline/scene_pipeline.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl_grasp_msgs/ObjectGraspArray.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <Eigen/Geometry>

#include <memory>
#include <optional>
#include <string>

namespace pcl_grasp_ros
{
/** What pcl_grasp_node and GraspNodelet run: subscribes `points` (sensor_msgs/PointCloud2), runs
 * the scene pipeline (or, in object mode, the single-object pipeline) on each cloud, and publishes
 * `objects` (pcl_grasp_msgs/ObjectGraspArray), `grasps` (geometry_msgs/PoseArray) and `markers`
 * (visualization_msgs/MarkerArray) with the cloud's stamp, in its frame (or ~target_frame).
 *
 * A cloud that cannot be used (a malformed message, no finite point, a frame tf2 does not know,
 * a cloud the pipeline refuses) gets one ROS_ERROR naming the problem, throttled per kind of
 * problem (ErrorThrottle), and no output; the node goes on with the next.
 *
 * The callback runs in the node handle's callback queue: one cloud at a time, ~queue_size clouds
 * waiting at most (1: latest only). Published messages are shared pointers, so a subscriber in the
 * same nodelet manager gets them without a copy (and the cloud arrives without one from a camera
 * nodelet). */
class GraspNode
{
public:
  /** Reads the parameters (GraspNodeParameters::read), builds the pipeline, subscribes and
   * advertises on node. Throws pcl_grasp::ParameterError, ConfigError or ModelError for a bad
   * parameter, configuration or bundle: a node that cannot run should not start. */
  GraspNode(const ros::NodeHandle& node, const ros::NodeHandle& private_node);

  /** One cloud, start to end (the subscription's callback). */
  void
  onCloud(const sensor_msgs::PointCloud2::ConstPtr& message);

  const GraspNodeParameters&
  getParameters() const
  {
    return parameters_;
  }

  static const char*
  getClassName()
  {
    return "GraspNode";
  }

private:
  /** The transform from source to target at stamp, or a CloudMessageError of kind "frame". */
  Eigen::Isometry3d
  lookupTransform(const std::string& target, const std::string& source, const ros::Time& stamp);
  /** The camera's pose in the cloud's frame (nullopt: "none"); its origin is the camera's
   * position, its rotation the optical frame's axes. */
  std::optional<Eigen::Isometry3d>
  cameraPose(const sensor_msgs::PointCloud2& message);
  /** With ~up_frame: ~up in the cloud's frame, set on the pipeline if it changed. */
  void
  applyUp(const sensor_msgs::PointCloud2& message);
  pcl_grasp_msgs::ObjectGraspArray::Ptr
  runPipeline(const sensor_msgs::PointCloud2& message);
  void
  reportError(const std::string& kind, const sensor_msgs::PointCloud2& message,
              const std::string& problem);

  ros::NodeHandle node_;
  /** The node's (or nodelet's) name, for the log. */
  std::string name_;
  GraspNodeParameters parameters_;
  std::unique_ptr<pcl_grasp::ScenePipeline<pcl::PointXYZ>> scene_pipeline_;
  std::unique_ptr<pcl_grasp::Pipeline<pcl::PointXYZ>> object_pipeline_;
  pcl_grasp::GripperModel gripper_;
  /** The up last set on the pipeline by applyUp. */
  std::optional<Eigen::Vector3f> applied_up_;
  CloudMessageReader reader_;
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud_;
  ErrorThrottle errors_;
  std::shared_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Subscriber points_;
  ros::Publisher objects_;
  ros::Publisher grasps_;
  ros::Publisher markers_;
};

}  // namespace pcl_grasp_ros
