#include <pcl_grasp_ros/grasp_node_parameters.h>

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/pipeline/scene_config.h>

#include <cmath>
#include <memory>
#include <vector>

namespace pcl_grasp_ros
{
namespace
{
using pcl_grasp::ParameterError;

std::string
qualified(const ros::NodeHandle& node, const std::string& name)
{
  return node.resolveName(name);
}

/** A parameter of the type T if set; ParameterError if set to another type. */
template <typename T>
std::optional<T>
optionalParameter(const ros::NodeHandle& node, const std::string& name, const char* type)
{
  if (!node.hasParam(name))
    return std::nullopt;
  T value;
  if (!node.getParam(name, value))
    throw ParameterError(qualified(node, name) + ": expected " + type);
  return value;
}

std::optional<Eigen::Vector3f>
vectorParameter(const ros::NodeHandle& node, const std::string& name)
{
  const auto values = optionalParameter<std::vector<double>>(node, name, "a list of 3 numbers");
  if (!values)
    return std::nullopt;
  if (values->size() != 3)
    throw ParameterError(qualified(node, name) + ": expected 3 numbers, got " +
                         std::to_string(values->size()));
  const Eigen::Vector3f v((*values)[0], (*values)[1], (*values)[2]);
  if (!v.allFinite() || v.norm() == 0.f)
    throw ParameterError(qualified(node, name) + ": must be finite and non-zero");
  return v.normalized();
}
}  // namespace

Eigen::Vector3f
upInCloudFrame(const Eigen::Isometry3d& cloud_from_up, const Eigen::Vector3f& up)
{
  return (cloud_from_up.linear() * up.cast<double>()).normalized().cast<float>();
}

GraspNodeParameters
GraspNodeParameters::read(const ros::NodeHandle& node)
{
  GraspNodeParameters p;
  p.config_path = optionalParameter<std::string>(node, "config", "a file path")
                      .value_or(pcl_grasp::defaultConfigPath());
  p.model_folder = optionalParameter<std::string>(node, "model", "a folder path").value_or("");
  const std::string mode = optionalParameter<std::string>(node, "mode", "scene or object")
                               .value_or("scene");
  if (mode == "scene")
    p.mode = GraspNodeMode::scene;
  else if (mode == "object")
    p.mode = GraspNodeMode::object;
  else
    throw ParameterError(qualified(node, "mode") + ": expected scene or object, got '" + mode +
                         "'");
  p.target_frame = optionalParameter<std::string>(node, "target_frame", "a frame id").value_or("");
  p.camera_frame = optionalParameter<std::string>(node, "camera_frame", "a frame id").value_or("");
  if (p.camera_frame == "none" && p.mode == GraspNodeMode::scene)
    throw ParameterError(qualified(node, "camera_frame") +
                         ": 'none' is for object mode; a scene needs the camera's position");
  p.up = vectorParameter(node, "up");
  p.up_frame = optionalParameter<std::string>(node, "up_frame", "a frame id").value_or("");
  if (!p.up_frame.empty() && !p.up)
    p.up = Eigen::Vector3f::UnitZ();
  p.tf_timeout_s = optionalParameter<double>(node, "tf_timeout", "seconds").value_or(0.1);
  if (!(std::isfinite(p.tf_timeout_s) && p.tf_timeout_s >= 0.0))
    throw ParameterError(qualified(node, "tf_timeout") + ": must be finite and >= 0");
  p.error_period_s = optionalParameter<double>(node, "error_period", "seconds").value_or(5.0);
  if (!(std::isfinite(p.error_period_s) && p.error_period_s >= 0.0))
    throw ParameterError(qualified(node, "error_period") + ": must be finite and >= 0");
  p.queue_size = optionalParameter<int>(node, "queue_size", "an integer").value_or(1);
  if (p.queue_size < 1)
    throw ParameterError(qualified(node, "queue_size") + ": must be >= 1, got " +
                         std::to_string(p.queue_size));
  return p;
}

pcl_grasp::PipelineConfig
GraspNodeParameters::pipelineConfig() const
{
  pcl_grasp::PipelineConfig config = pcl_grasp::loadPipelineConfig(config_path);
  if (!model_folder.empty())
    pcl_grasp::setModelFolder(config, model_folder);
  auto scene = std::make_shared<pcl_grasp::SceneConfig>(config.scene ? *config.scene
                                                                      : pcl_grasp::SceneConfig{});
  // With an up_frame the node sets the up of each cloud's frame before running on it.
  const std::optional<Eigen::Vector3f> up_here = up_frame.empty() ? up : std::nullopt;
  if (mode == GraspNodeMode::scene) {
    if (up_here)
      scene->table.expected_up = *up_here;
  }
  else {
    config.alignment.up = up_here.value_or(defaultObjectUp());
  }
  config.scene = scene;
  return config;
}

}  // namespace pcl_grasp_ros
