#pragma once

#include <pcl_grasp/grasping/scene_collision_check.h>
#include <pcl_grasp/segmentation/table_plane_segmentation.h>
#include <pcl_grasp/segmentation/tabletop_object_extraction.h>

#include <cstddef>
#include <memory>

namespace pcl_grasp
{
struct PipelineConfig;

/** The `scene:` section of a pipeline configuration: how ScenePipeline finds the table and the
 * objects of a whole frame, checks their grasps against the scene, and which object pipeline each
 * object goes through (docs/scenes.md has every key).
 *
 * \code
 * scene:
 *   table: {up: [0, -1, 0], max_tilt_deg: 45}   # the camera frame of a Kinect: +Y down
 *   objects: {min_height_m: 0.01, cluster_tolerance_m: 0.035, max_objects: 16}
 *   collision: {enabled: true, tolerance_m: 0.003}
 *   pipeline:                                   # replaces these keys of the file for the objects
 *     filters: [{type: voxel_grid, leaf_size_m: 0.003}]
 * \endcode */
struct SceneConfig
{
  TablePlaneSegmentationParameters table;
  TabletopObjectExtractionParameters objects;
  /** Most objects classified per frame, >= 1: the largest are kept, the others reported in a
   * warning (each object costs a pipeline run). */
  std::size_t max_objects = 16;
  /** Check the grasps against the table and the other objects (SceneCollisionCheck). */
  bool check_collisions = true;
  SceneCollisionCheck::Parameters collision;
  /** Obstacles are the scene's points from objects.min_height_m up to objects.max_height_m plus
   * this above the table, m, >= 0 (the gripper comes from above the objects too). */
  float obstacle_headroom_m = 0.2f;
  /** Most points of an unorganized cloud, >= 1 (its clustering is a k-d tree radius search per
   * point above the table; an organized cloud has no such limit below the object pipeline's
   * max_input_points). */
  std::size_t max_unorganized_points = 1'000'000;
  /** The object pipeline the objects go through: the file's own, with the keys of
   * `scene.pipeline` replacing the file's. Null: the configuration's own pipeline. */
  std::shared_ptr<const PipelineConfig> object_pipeline;
};

/** Throws ParameterError naming a field of the scene section out of range (max_objects,
 * obstacle_headroom_m, max_unorganized_points; the stages check their own parameters). */
void
validateSceneConfig(const SceneConfig& scene);

}  // namespace pcl_grasp
