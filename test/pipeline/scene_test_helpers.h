#pragma once
// Shared by the scene tests: a synthetic frame of three objects apart on a table, and a scene
// pipeline over the small classifier of pipeline_test_helpers.h.

#include "pipeline_test_helpers.h"
#include "synthetic_scene.h"

#include <pcl_grasp/pipeline/pipeline.h>
#include <pcl_grasp/pipeline/scene_pipeline.h>

#include <memory>

namespace pcl_grasp_test
{
/** A bottle, a mug and a bowl standing apart, seen by the default SceneCamera. */
inline const SyntheticScene&
threeObjectScene()
{
  static const SyntheticScene scene = makeSyntheticScene(
      {{bottleMesh(), {-0.2f, 0.05f}}, {mugMesh(), {0.f, -0.05f}, 0.7f}, {bowlMesh(), {0.22f, 0.05f}}});
  return scene;
}

/** The object pipeline: voxel grid 3 mm, "ours", the small classifier, the default grasp plan. */
inline std::shared_ptr<pcl_grasp::Pipeline<pcl::PointXYZ>>
smallObjectPipeline()
{
  auto pipeline = std::make_shared<pcl_grasp::Pipeline<pcl::PointXYZ>>();
  pipeline->addFilter(pcl_grasp::makeVoxelGridStage<pcl::PointXYZ>({0.003f, 1}));
  pipeline->setSignature(pcl_grasp::makeSignatureEstimator("ours"));
  pipeline->setClassifier(smallClassifier());
  return pipeline;
}

/** Every surface kept (min_surface_points 1), so that the objects are exactly the labelled
 * pixels above min_height. */
inline pcl_grasp::SceneConfig
exactSceneConfig()
{
  pcl_grasp::SceneConfig config;
  config.objects.min_surface_points = 1;
  return config;
}

}  // namespace pcl_grasp_test
