#pragma once

#include <pcl_grasp/grasping/scene_collision_check.h>
#include <pcl_grasp/pipeline/pipeline.h>
#include <pcl_grasp/pipeline/pipeline_config.h>
#include <pcl_grasp/pipeline/scene_config.h>
#include <pcl_grasp/pipeline/scene_result.h>
#include <pcl_grasp/segmentation/table_plane_segmentation.h>
#include <pcl_grasp/segmentation/tabletop_object_extraction.h>

#include <pcl/point_cloud.h>

#include <memory>

namespace pcl_grasp
{
/** From one depth-camera frame to a class and a grasp for every object on the table:
 * TablePlaneSegmentation -> TabletopObjectExtraction -> for each object, its points in its table
 * frame (TableFrame: +Z the table normal, +X from the camera) through the single-object Pipeline
 * with the camera's position known, its grasp checked against the scene (SceneCollisionCheck: the
 * table plane and every other point above the table, the other objects named) and mapped back to
 * the frame.
 *
 * The frame is a cloud in the camera's frame, or any frame whose sensor_origin_ is the camera's
 * position; organized (a depth image, the fast path) or not. A frame without a table or without
 * objects is not an error: the result says so in its warnings.
 *
 * \code
 * pcl_grasp::ScenePipeline<pcl::PointXYZRGBA> scene(pcl_grasp::loadPipelineConfig(path));
 * const pcl_grasp::SceneResult result = scene.run(frame);
 * for (const auto& object : result.objects)
 *   std::cout << object.id << " " << object.result.label << " "
 *             << object.grasp.position.transpose() << "\n";
 * \endcode
 *
 * Not thread-safe: one ScenePipeline per thread. */
template <typename PointT>
class ScenePipeline
{
public:
  using Ptr = std::shared_ptr<ScenePipeline<PointT>>;
  using ConstPtr = std::shared_ptr<const ScenePipeline<PointT>>;
  using PointCloud = pcl::PointCloud<PointT>;
  using ObjectPipeline = Pipeline<pcl::PointXYZ>;

  /** The configuration's scene: section (its defaults when it has none) and object pipeline.
   * Throws as Pipeline's constructor, and ParameterError (as ConfigError) for scene parameters out
   * of range. */
  explicit ScenePipeline(const PipelineConfig& config);
  /** A scene configuration and an object pipeline built in code; ParameterError for a null
   * pipeline or parameters out of range. */
  ScenePipeline(const SceneConfig& scene, const std::shared_ptr<ObjectPipeline>& objects);

  /** Throws ParameterError for parameters out of range. */
  void
  setSceneConfig(const SceneConfig& scene);
  const SceneConfig&
  getSceneConfig() const
  {
    return scene_;
  }
  const std::shared_ptr<ObjectPipeline>&
  getObjectPipeline() const
  {
    return objects_;
  }

  /** Segments the frame and runs every object. Throws InputError for a null or empty cloud, one
   * over the object pipeline's max_input_points, an unorganized one over max_unorganized_points,
   * or a finite point beyond Pipeline::kMaxCoordinateM; whatever the object pipeline throws
   * other than InputError (ModelError: no classifier). An object the pipeline rejects with an
   * InputError is kept, unclassified, with the message in its error. */
  SceneResult
  run(const typename PointCloud::ConstPtr& cloud);

  static const char*
  getClassName()
  {
    return "ScenePipeline";
  }

private:
  void
  buildObstacles(const PointCloud& cloud, const SceneResult& result);

  SceneConfig scene_;
  std::shared_ptr<ObjectPipeline> objects_;
  TablePlaneSegmentation<PointT> table_segmentation_;
  TabletopObjectExtraction<PointT> extraction_;
  std::shared_ptr<SceneCollisionCheck> collision_check_;
};

}  // namespace pcl_grasp
