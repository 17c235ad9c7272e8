#include <pcl_grasp_ros/grasp_node.h>
#include <pcl_grasp_ros/object_grasp_messages.h>

#include <pcl_grasp/core/errors.h>

#include <geometry_msgs/PoseArray.h>
#include <tf2/exceptions.h>
#include <visualization_msgs/MarkerArray.h>

#include <boost/make_shared.hpp>

#include <chrono>
#include <cstdio>

namespace pcl_grasp_ros
{
namespace
{
Eigen::Isometry3d
isometry(const geometry_msgs::Transform& t)
{
  Eigen::Quaterniond q(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z);
  q.normalize();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = q.toRotationMatrix();
  out.translation() = Eigen::Vector3d(t.translation.x, t.translation.y, t.translation.z);
  return out;
}

double
millisecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

std::string
vectorText(const Eigen::Vector3f& v)
{
  char text[96];
  std::snprintf(text, sizeof text, "[%.3g, %.3g, %.3g]", v.x(), v.y(), v.z());
  return text;
}
}  // namespace

GraspNode::GraspNode(const ros::NodeHandle& node, const ros::NodeHandle& private_node)
  : node_(node),
    name_(private_node.getNamespace()),
    parameters_(GraspNodeParameters::read(private_node)),
    cloud_(new pcl::PointCloud<pcl::PointXYZ>),
    errors_(parameters_.error_period_s)
{
  const pcl_grasp::PipelineConfig config = parameters_.pipelineConfig();
  const pcl_grasp::Pipeline<pcl::PointXYZ>* objects = nullptr;
  std::string up_text;
  if (parameters_.mode == GraspNodeMode::scene) {
    scene_pipeline_ = std::make_unique<pcl_grasp::ScenePipeline<pcl::PointXYZ>>(config);
    objects = scene_pipeline_->getObjectPipeline().get();
    const auto& up = scene_pipeline_->getSceneConfig().table.expected_up;
    up_text = up ? vectorText(*up) : "any";
  }
  else {
    object_pipeline_ = std::make_unique<pcl_grasp::Pipeline<pcl::PointXYZ>>(config);
    objects = object_pipeline_.get();
    up_text = vectorText(object_pipeline_->getAlignment().up);
  }
  if (!objects->getClassifier())
    throw pcl_grasp::ModelError(parameters_.config_path +
                                ": no model (set model: in the file, or ~model)");
  gripper_ = objects->getGraspPlanner()->getPlan().gripper;
  reader_ = CloudMessageReader(objects->getMaxInputPoints());

  if (!parameters_.up_frame.empty())
    up_text = vectorText(*parameters_.up) + " in " + parameters_.up_frame;
  const bool needs_tf = !parameters_.target_frame.empty() || !parameters_.up_frame.empty() ||
                        (!parameters_.camera_frame.empty() && parameters_.camera_frame != "none");
  if (needs_tf) {
    tf_buffer_ = std::make_shared<tf2_ros::Buffer>();
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, node_);
  }
  points_ = node_.subscribe("points", static_cast<std::uint32_t>(parameters_.queue_size),
                            &GraspNode::onCloud, this, ros::TransportHints().tcpNoDelay());
  objects_ = node_.advertise<pcl_grasp_msgs::ObjectGraspArray>("objects", 1);
  grasps_ = node_.advertise<geometry_msgs::PoseArray>("grasps", 1);
  markers_ = node_.advertise<visualization_msgs::MarkerArray>("markers", 1);
  ROS_INFO("%s: %s mode, configuration %s, model %s, up %s; subscribed to %s (queue %d)%s%s",
           name_.c_str(),
           parameters_.mode == GraspNodeMode::scene ? "scene" : "object",
           parameters_.config_path.c_str(), config.model_folder.c_str(), up_text.c_str(),
           points_.getTopic().c_str(), parameters_.queue_size,
           parameters_.target_frame.empty() ? "" : ", results in ",
           parameters_.target_frame.c_str());
}

Eigen::Isometry3d
GraspNode::lookupTransform(const std::string& target, const std::string& source,
                           const ros::Time& stamp)
{
  if (source.empty())
    throw CloudMessageError("frame", "the cloud has no frame_id, needed for the transform to '" +
                                         target + "'");
  try {
    return isometry(tf_buffer_->lookupTransform(target, source, stamp,
                                                ros::Duration(parameters_.tf_timeout_s))
                        .transform);
  }
  catch (const tf2::TransformException& e) {
    throw CloudMessageError("frame", "no transform from '" + source + "' to '" + target + "': " +
                                         e.what());
  }
}

std::optional<Eigen::Isometry3d>
GraspNode::cameraPose(const sensor_msgs::PointCloud2& message)
{
  const std::string& camera = parameters_.camera_frame;
  if (camera == "none")
    return std::nullopt;
  if (camera.empty() || camera == message.header.frame_id)
    return Eigen::Isometry3d::Identity();
  return lookupTransform(message.header.frame_id, camera, message.header.stamp);
}

void
GraspNode::applyUp(const sensor_msgs::PointCloud2& message)
{
  const std::string& frame = parameters_.up_frame;
  if (frame.empty())
    return;
  const Eigen::Vector3f up =
      frame == message.header.frame_id
          ? parameters_.up->normalized()
          : upInCloudFrame(lookupTransform(message.header.frame_id, frame, message.header.stamp),
                           *parameters_.up);
  if (applied_up_ && *applied_up_ == up)
    return;
  if (scene_pipeline_) {
    pcl_grasp::SceneConfig scene = scene_pipeline_->getSceneConfig();
    scene.table.expected_up = up;
    scene_pipeline_->setSceneConfig(scene);
  }
  else {
    pcl_grasp::UprightAlignmentParameters alignment = object_pipeline_->getAlignment();
    alignment.up = up;
    object_pipeline_->setAlignment(alignment);
  }
  applied_up_ = up;
}

pcl_grasp_msgs::ObjectGraspArray::Ptr
GraspNode::runPipeline(const sensor_msgs::PointCloud2& message)
{
  reader_.read(message, *cloud_);
  const std::optional<Eigen::Isometry3d> camera = cameraPose(message);
  applyUp(message);
  // Looked up before the pipeline runs: a cloud whose results could not be placed is not worth
  // the work.
  std::optional<Eigen::Isometry3d> to_target;
  const std::string& target = parameters_.target_frame;
  if (!target.empty() && target != message.header.frame_id)
    to_target = lookupTransform(target, message.header.frame_id, message.header.stamp);

  auto objects = boost::make_shared<pcl_grasp_msgs::ObjectGraspArray>();
  if (scene_pipeline_) {
    // As PCL's drivers say where the camera is: the table's normals are computed in its frame.
    setSensorPose(*cloud_, *camera);
    *objects = sceneMessage(scene_pipeline_->run(cloud_), message.header);
  }
  else {
    std::optional<Eigen::Vector3f> position;
    if (camera)
      position = camera->translation().cast<float>();
    *objects = objectMessage(object_pipeline_->run(cloud_, position), *cloud_, message.header);
  }
  if (to_target)
    transformObjects(*objects, *to_target, target);
  else if (!target.empty())
    objects->header.frame_id = target;
  return objects;
}

void
GraspNode::onCloud(const sensor_msgs::PointCloud2::ConstPtr& message)
{
  const auto start = std::chrono::steady_clock::now();
  try {
    const pcl_grasp_msgs::ObjectGraspArray::Ptr objects = runPipeline(*message);
    auto grasps = boost::make_shared<geometry_msgs::PoseArray>(graspPoses(*objects));
    auto markers = boost::make_shared<visualization_msgs::MarkerArray>(graspMarkers(*objects, gripper_));
    objects->callback_ms = millisecondsSince(start);
    objects_.publish(objects);
    grasps_.publish(grasps);
    markers_.publish(markers);
  }
  catch (const CloudMessageError& e) {
    reportError(e.kind(), *message, e.what());
  }
  catch (const pcl_grasp::InputError& e) {
    reportError("input", *message, e.what());
  }
  catch (const pcl_grasp::Error& e) {
    reportError("pipeline", *message, e.what());
  }
  catch (const std::exception& e) {
    reportError("internal", *message, e.what());
  }
}

void
GraspNode::reportError(const std::string& kind, const sensor_msgs::PointCloud2& message,
                       const std::string& problem)
{
  std::size_t suppressed = 0;
  if (!errors_.admit(kind, ros::WallTime::now().toSec(), suppressed))
    return;
  std::string more;
  if (suppressed > 0)
    more = " (" + std::to_string(suppressed) + " more of this kind since the last report)";
  ROS_ERROR("%s: cloud dropped [%s] (frame '%s', stamp %.6f, %ux%u): %s; no output for it%s",
            name_.c_str(), kind.c_str(), message.header.frame_id.c_str(),
            message.header.stamp.toSec(), message.width, message.height, problem.c_str(),
            more.c_str());
}

}  // namespace pcl_grasp_ros
