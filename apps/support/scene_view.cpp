#include "scene_view.h"

#include <pcl_grasp/io/scene_loader.h>
#include <pcl_grasp/pipeline/pipeline_config.h>
#include <pcl_grasp/pipeline/scene_config.h>
#include <pcl_grasp/pipeline/scene_pipeline.h>
#include <pcl_grasp/render/scene_figure.h>

#include <filesystem>
#include <iostream>
#include <memory>

namespace pcl_grasp_apps
{
int
drawSceneFigure(const SceneViewOptions& options, const std::string& app)
{
  namespace fs = std::filesystem;
  pcl_grasp::PipelineConfig config = pcl_grasp::loadPipelineConfig(
      options.config_path.empty() ? pcl_grasp::defaultConfigPath() : options.config_path);
  auto scene = std::make_shared<pcl_grasp::SceneConfig>(config.scene ? *config.scene
                                                                      : pcl_grasp::SceneConfig{});
  if (!options.model.empty()) {
    config.model_folder = fs::absolute(options.model).lexically_normal().string();
    if (scene->object_pipeline) {
      auto objects = std::make_shared<pcl_grasp::PipelineConfig>(*scene->object_pipeline);
      objects->model_folder = config.model_folder;
      scene->object_pipeline = objects;
    }
  }
  if (options.up)
    scene->table.expected_up = *options.up;
  config.scene = scene;
  pcl_grasp::ScenePipeline<pcl::PointXYZRGBA> pipeline(config);

  pcl_grasp::io::SceneLoadReport report;
  auto cloud = pcl_grasp::io::loadScene(options.file, options.limits, &report);
  if (options.sensor_origin)
    cloud->sensor_origin_.head<3>() = *options.sensor_origin;
  pcl_grasp::SceneFigureData data;
  data.name = options.file;
  data.cloud = cloud;
  data.has_colour = report.has_colour;
  data.result = pipeline.run(cloud);
  data.gripper = pipeline.getObjectPipeline()->getGraspPlanner()->getPlan().gripper;
  pcl_grasp::SceneFigure::Parameters parameters;
  // An organized frame is drawn at its own size unless told otherwise.
  parameters.panel_width = options.panel_width.value_or(
      report.organized ? static_cast<int>(report.width) : parameters.panel_width);
  parameters.panel_height = options.panel_height.value_or(
      report.organized ? static_cast<int>(report.height) : parameters.panel_height);
  parameters.show_timings = options.show_timings;
  pcl_grasp::SceneFigure(parameters).render(data).savePng(options.output);
  std::cerr << app << ": " << options.file << ": " << data.result.objects.size()
            << " objects; wrote " << options.output << std::endl;
  return 0;
}

}  // namespace pcl_grasp_apps
