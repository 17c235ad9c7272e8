#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/io/object_loader.h>
#include <pcl_grasp/pipeline/classify.h>

namespace pcl_grasp
{
Classify::Classify(const std::string& config_path)
  : Classify(loadPipelineConfig(config_path))
{}

Classify::Classify(const PipelineConfig& config)
  : pipeline_(std::make_shared<Pipeline<pcl::PointXYZ>>(config))
{}

Classify::Classify(const std::shared_ptr<Pipeline<pcl::PointXYZ>>& pipeline) : pipeline_(pipeline)
{
  if (!pipeline_)
    throw ParameterError(std::string(getClassName()) + ": null pipeline");
}

void
Classify::setPointCloud(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud)
{
  if (!cloud)
    throw InputError(std::string(getClassName()) + ": setPointCloud: null cloud");
  cloud_ = cloud;
  result_.reset();
}

void
Classify::setPointCloud(const std::string& file, const io::LoadOptions& options)
{
  setPointCloud(io::loadObject<pcl::PointXYZ>(file, options));
}

void
Classify::setSensorOrigin(const std::optional<Eigen::Vector3f>& sensor_origin)
{
  if (sensor_origin && !sensor_origin->allFinite())
    throw ParameterError(std::string(getClassName()) + ": setSensorOrigin: not finite");
  sensor_origin_given_ = true;
  sensor_origin_ = sensor_origin;
  result_.reset();
}

void
Classify::useCloudSensorOrigin()
{
  sensor_origin_given_ = false;
  sensor_origin_.reset();
  result_.reset();
}

const PipelineResult&
Classify::compute()
{
  if (!cloud_)
    throw InputError(std::string(getClassName()) +
                     ": no point cloud set (call setPointCloud before asking for a result)");
  if (!result_)
    result_ = sensor_origin_given_ ? pipeline_->run(cloud_, sensor_origin_)
                                   : pipeline_->run(cloud_);
  return *result_;
}

const Grasp&
Classify::grasp()
{
  const PipelineResult& result = compute();
  if (!result.has_grasp) {
    std::string why;
    for (const auto& warning : result.warnings)
      why += (why.empty() ? "" : "; ") + warning;
    throw InputError(std::string(getClassName()) + ": no grasp for this " + result.label +
                     (why.empty() ? std::string() : ": " + why));
  }
  return result.grasp;
}

std::string
Classify::getObjectClass()
{
  return compute().label;
}

Eigen::Vector3f
Classify::getGrippingPoint()
{
  return grasp().position;
}

Eigen::Vector3f
Classify::getGrippingVector()
{
  return grasp().approach();
}

const PipelineResult&
Classify::getResult()
{
  return compute();
}

}  // namespace pcl_grasp
