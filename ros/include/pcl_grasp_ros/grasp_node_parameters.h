#pragma once

#include <pcl_grasp/pipeline/pipeline_config.h>

#include <pcl/point_cloud.h>
#include <ros/node_handle.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>
#include <string>

namespace pcl_grasp_ros
{
/** What the node runs on each cloud. */
enum class GraspNodeMode
{
  scene,  ///< a whole camera frame: ScenePipeline (table, objects, a grasp each)
  object  ///< a pre-segmented cloud of one object: Pipeline
};

/** The node's private parameters (docs/ros.md has the table). */
struct GraspNodeParameters
{
  /** ~config: the pipeline configuration file (default: pcl_grasp::defaultConfigPath(), the
   * shipped models/default/pipeline.yaml, whose scene: section is for a Kinect-class camera). */
  std::string config_path;
  /** ~model: a bundle folder replacing the configuration's model (empty: the configuration's). */
  std::string model_folder;
  /** ~mode: "scene" (default) or "object". */
  GraspNodeMode mode = GraspNodeMode::scene;
  /** ~target_frame: when set, the results are transformed (tf2, at the cloud's stamp) into this
   * frame and published in it; empty: in the cloud's frame. */
  std::string target_frame;
  /** ~camera_frame: the camera's frame, when the clouds come in another (looked up with tf2 at
   * the cloud's stamp; its origin is the camera's position). Empty: the cloud's frame is the
   * camera's (a driver's optical frame), the camera at its origin. "none" (object mode only):
   * the camera's position is not known. */
  std::string camera_frame;
  /** ~up: [x, y, z], the up direction, in the cloud's frame (or in up_frame when that is set).
   * Scene mode: the table's expected up (replaces the configuration's scene.table.up; unset keeps
   * it, [0, -1, 0] in the shipped one). Object mode: the object's up (replaces alignment.up;
   * unset: [0, -1, 0], a level camera's optical frame, +Y down). */
  std::optional<Eigen::Vector3f> up;
  /** ~up_frame: the frame ~up is given in (unset ~up then means [0, 0, 1], a robot base's up);
   * for each cloud it is turned into the cloud's frame with tf2 at the cloud's stamp, so that a
   * camera on a tilting head, or clouds in several frames, keep the right up. Empty: ~up is in the
   * cloud's frame. */
  std::string up_frame;
  /** ~tf_timeout: how long a cloud waits for its transforms, s, >= 0 (default 0.1). */
  double tf_timeout_s = 0.1;
  /** ~error_period: at most one error line per kind of problem per this many seconds (default
   * 5; 0 logs every one). */
  double error_period_s = 5.0;
  /** ~queue_size: clouds kept waiting while one is processed, >= 1 (default 1: only the latest,
   * older ones are dropped; raise it to process every cloud of a bag). */
  int queue_size = 1;

  /** Reads them from the node's private handle. Throws pcl_grasp::ParameterError naming the
   * parameter for a wrong type or a value out of range. */
  static GraspNodeParameters
  read(const ros::NodeHandle& private_node);

  /** The pipeline configuration these parameters make: the file, its model replaced by
   * model_folder (also for the scene's object pipeline), the up direction of the mode set. Throws
   * pcl_grasp::ConfigError as loadPipelineConfig. */
  pcl_grasp::PipelineConfig
  pipelineConfig() const;
};

/** up (given in another frame) in the cloud's frame, where cloud_from_up maps the other frame's
 * coordinates to the cloud's: what the node sets on the pipeline for each cloud when ~up_frame is
 * set. Unit length. */
Eigen::Vector3f
upInCloudFrame(const Eigen::Isometry3d& cloud_from_up, const Eigen::Vector3f& up);

/** The camera's pose in the cloud's frame as PCL keeps it: sensor_origin_ its position,
 * sensor_orientation_ its rotation (the camera's axes in the cloud's frame). */
template <typename PointT>
void
setSensorPose(pcl::PointCloud<PointT>& cloud, const Eigen::Isometry3d& camera_in_cloud)
{
  cloud.sensor_origin_.template head<3>() = camera_in_cloud.translation().cast<float>();
  cloud.sensor_origin_[3] = 0.f;
  cloud.sensor_orientation_ = Eigen::Quaternionf(camera_in_cloud.linear().cast<float>());
}

/** The object mode's up when ~up is not set: -Y, up in a level camera's optical frame. */
inline Eigen::Vector3f
defaultObjectUp()
{
  return -Eigen::Vector3f::UnitY();
}

}  // namespace pcl_grasp_ros
