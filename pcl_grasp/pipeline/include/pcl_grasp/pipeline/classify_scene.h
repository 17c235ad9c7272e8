#pragma once

#include <pcl_grasp/pipeline/pipeline_config.h>
#include <pcl_grasp/pipeline/scene_pipeline.h>
#include <pcl_grasp/pipeline/scene_result.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace pcl_grasp
{
/** Classify's counterpart for a whole frame: a ScenePipeline<pcl::PointXYZRGBA> behind a few
 * calls. The work is done on the first get after a set.
 *
 * \code
 * pcl_grasp::ClassifyScene scene;  // models/default/pipeline.yaml and its scene: section
 * scene.setScene("frame.pcd");     // organized, camera frame
 * for (const auto& object : scene.getObjects())
 *   std::cout << object.result.label << " at " << object.segment.centroid.transpose() << "\n";
 * \endcode
 *
 * Positions are in the frame of the cloud given (the camera's), metres for files. */
class ClassifyScene
{
public:
  /** Loads the configuration and its bundle. Throws ConfigError / ModelError (see Pipeline). */
  explicit ClassifyScene(const std::string& config_path = defaultConfigPath());
  explicit ClassifyScene(const PipelineConfig& config);
  /** Uses a scene pipeline built in code; throws ParameterError for a null one. */
  explicit ClassifyScene(const std::shared_ptr<ScenePipeline<pcl::PointXYZRGBA>>& pipeline);

  /** The frame: organized or not, in the camera's frame (or with sensor_origin_ the camera's
   * position). Throws InputError for a null cloud. */
  void
  setScene(const pcl::PointCloud<pcl::PointXYZRGBA>::ConstPtr& cloud);
  /** Loads a frame file (io::loadScene: an organized PCD keeps its layout, NaN points and
   * colour). Throws InputError naming the file. */
  void
  setScene(const std::string& file);

  /** The objects found, largest first; empty when there is no table or nothing on it (getResult()
   * warnings say why). Throws InputError before any setScene; whatever ScenePipeline::run
   * throws. */
  const std::vector<SceneObjectResult>&
  getObjects();
  /** The table (found false when there is none). */
  const TablePlane&
  getTable();
  const SceneResult&
  getResult();

  const std::shared_ptr<ScenePipeline<pcl::PointXYZRGBA>>&
  getPipeline() const
  {
    return pipeline_;
  }

  static const char*
  getClassName()
  {
    return "ClassifyScene";
  }

private:
  const SceneResult&
  compute();

  std::shared_ptr<ScenePipeline<pcl::PointXYZRGBA>> pipeline_;
  pcl::PointCloud<pcl::PointXYZRGBA>::ConstPtr cloud_;
  std::optional<SceneResult> result_;
};

}  // namespace pcl_grasp
