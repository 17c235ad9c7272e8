#include <pcl_grasp/pipeline/impl/scene_pipeline.hpp>

#include <pcl/point_types.h>

namespace pcl_grasp
{
void
validateSceneConfig(const SceneConfig& scene)
{
  const std::string who = "ScenePipeline: ";
  if (scene.max_objects < 1)
    throw ParameterError(who + "max_objects must be >= 1");
  if (!(std::isfinite(scene.obstacle_headroom_m) && scene.obstacle_headroom_m >= 0.f))
    throw ParameterError(who + "obstacle_headroom_m must be finite and >= 0");
  if (scene.max_unorganized_points < 1)
    throw ParameterError(who + "max_unorganized_points must be >= 1");
}

template class ScenePipeline<pcl::PointXYZ>;
template class ScenePipeline<pcl::PointXYZRGBA>;

}  // namespace pcl_grasp
