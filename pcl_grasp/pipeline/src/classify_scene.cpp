#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/io/scene_loader.h>
#include <pcl_grasp/pipeline/classify_scene.h>

namespace pcl_grasp
{
ClassifyScene::ClassifyScene(const std::string& config_path)
  : ClassifyScene(loadPipelineConfig(config_path))
{}

ClassifyScene::ClassifyScene(const PipelineConfig& config)
  : pipeline_(std::make_shared<ScenePipeline<pcl::PointXYZRGBA>>(config))
{}

ClassifyScene::ClassifyScene(const std::shared_ptr<ScenePipeline<pcl::PointXYZRGBA>>& pipeline)
  : pipeline_(pipeline)
{
  if (!pipeline_)
    throw ParameterError(std::string(getClassName()) + ": null scene pipeline");
}

void
ClassifyScene::setScene(const pcl::PointCloud<pcl::PointXYZRGBA>::ConstPtr& cloud)
{
  if (!cloud)
    throw InputError(std::string(getClassName()) + ": setScene: null cloud");
  cloud_ = cloud;
  result_.reset();
}

void
ClassifyScene::setScene(const std::string& file)
{
  setScene(io::loadScene(file));
}

const SceneResult&
ClassifyScene::compute()
{
  if (!cloud_)
    throw InputError(std::string(getClassName()) +
                     ": no scene set (call setScene before asking for a result)");
  if (!result_)
    result_ = pipeline_->run(cloud_);
  return *result_;
}

const std::vector<SceneObjectResult>&
ClassifyScene::getObjects()
{
  return compute().objects;
}

const TablePlane&
ClassifyScene::getTable()
{
  return compute().table;
}

const SceneResult&
ClassifyScene::getResult()
{
  return compute();
}

}  // namespace pcl_grasp
