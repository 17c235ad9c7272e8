#pragma once

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/pipeline/impl/pipeline.hpp>
#include <pcl_grasp/pipeline/scene_pipeline.h>

#include <pcl/point_types.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <string>

namespace pcl_grasp
{
namespace scene_pipeline_detail
{
/** The pipeline's optional grasp scene, cleared when it goes out of scope (also on a throw), so
 * that a user's pipeline is not left checking against an old frame. */
class GraspSceneGuard
{
public:
  explicit GraspSceneGuard(Pipeline<pcl::PointXYZ>& pipeline) : pipeline_(pipeline) {}
  ~GraspSceneGuard() { pipeline_.setGraspScene(std::nullopt); }
  GraspSceneGuard(const GraspSceneGuard&) = delete;
  GraspSceneGuard&
  operator=(const GraspSceneGuard&) = delete;

private:
  Pipeline<pcl::PointXYZ>& pipeline_;
};
}  // namespace scene_pipeline_detail

template <typename PointT>
ScenePipeline<PointT>::ScenePipeline(const PipelineConfig& config)
{
  const SceneConfig scene = config.scene ? *config.scene : SceneConfig{};
  objects_ = std::make_shared<ObjectPipeline>(scene.object_pipeline ? *scene.object_pipeline
                                                                    : config);
  try {
    setSceneConfig(scene);
  }
  catch (const ParameterError& e) {
    throw ConfigError(pipeline_detail::configMessage(config.source, "scene", e.what()));
  }
}

template <typename PointT>
ScenePipeline<PointT>::ScenePipeline(const SceneConfig& scene,
                                     const std::shared_ptr<ObjectPipeline>& objects)
  : objects_(objects)
{
  if (!objects_)
    throw ParameterError(std::string(getClassName()) + ": null object pipeline");
  setSceneConfig(scene);
}

template <typename PointT>
void
ScenePipeline<PointT>::setSceneConfig(const SceneConfig& scene)
{
  validateSceneConfig(scene);
  table_segmentation_.setParameters(scene.table);
  extraction_.setParameters(scene.objects);
  auto check = std::make_shared<SceneCollisionCheck>(scene.collision);
  check->setGripper(objects_->getGraspPlanner()->getPlan().gripper);
  collision_check_ = check;
  scene_ = scene;
}

template <typename PointT>
void
ScenePipeline<PointT>::buildObstacles(const PointCloud& cloud, const SceneResult& result)
{
  std::vector<int> owner_of(cloud.size(), -1);
  for (const auto& object : result.objects)
    for (const auto i : object.segment.indices)
      owner_of[i] = object.id;
  const float low = scene_.objects.min_height_m;
  const float high = scene_.objects.max_height_m + scene_.obstacle_headroom_m;
  auto points = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  std::vector<int> owners;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f p = cloud[i].getVector3fMap();
    if (!p.allFinite())
      continue;
    const float h = result.table.height(p);
    if (h > low && h <= high) {
      pcl::PointXYZ q;
      q.getVector3fMap() = p;
      points->push_back(q);
      owners.push_back(owner_of[i]);
    }
  }
  collision_check_->setObstacles(points, owners);
  collision_check_->setSupportPlane(result.table.coefficients);
}

template <typename PointT>
SceneResult
ScenePipeline<PointT>::run(const typename PointCloud::ConstPtr& cloud)
{
  using Clock = std::chrono::steady_clock;
  const auto since = [](const Clock::time_point& start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  };
  const std::string who = getClassName();
  if (!cloud)
    throw InputError(who + ": no input cloud");
  if (cloud->empty())
    throw InputError(who + ": the input cloud is empty");
  if (cloud->size() > objects_->getMaxInputPoints())
    throw InputError(who + "::run: the frame has " + std::to_string(cloud->size()) +
                     " points, over max_input_points = " +
                     std::to_string(objects_->getMaxInputPoints()));
  SceneResult result;
  result.input_points = cloud->size();
  result.organized = cloud->isOrganized();
  if (!result.organized && cloud->size() > scene_.max_unorganized_points)
    throw InputError(who + "::run: an unorganized cloud of " + std::to_string(cloud->size()) +
                     " points, over scene max_unorganized_points = " +
                     std::to_string(scene_.max_unorganized_points) +
                     " (give the organized frame, or downsample it first, e.g. pcl::VoxelGrid)");
  for (std::size_t i = 0; i < cloud->size(); ++i) {
    const Eigen::Vector3f p = (*cloud)[i].getVector3fMap();
    if (!p.allFinite())
      continue;
    if (p.cwiseAbs().maxCoeff() > ObjectPipeline::kMaxCoordinateM)
      throw InputError(who + "::run: point " + std::to_string(i) + " lies beyond " +
                       std::to_string(static_cast<int>(ObjectPipeline::kMaxCoordinateM)) +
                       " m of the origin (is the cloud in metres?)");
    ++result.finite_points;
  }
  const Eigen::Vector3f origin = cloud->sensor_origin_.template head<3>();
  if (!origin.allFinite() || origin.cwiseAbs().maxCoeff() > ObjectPipeline::kMaxCoordinateM)
    throw InputError(who + "::run: the frame's sensor origin is not finite or lies beyond " +
                     std::to_string(static_cast<int>(ObjectPipeline::kMaxCoordinateM)) + " m");
  result.sensor_origin = origin;

  const auto run_start = Clock::now();
  auto start = run_start;
  if (result.finite_points == 0) {
    result.table.problem = "the frame has no finite point";
    result.warnings.push_back("no table: " + result.table.problem);
    result.timings_ms.emplace_back("total", since(run_start));
    return result;
  }
  table_segmentation_.setInputCloud(cloud);
  table_segmentation_.segment(result.table);
  table_segmentation_.setInputCloud(typename PointCloud::ConstPtr());
  result.timings_ms.emplace_back("table", since(start));
  if (!result.table.found) {
    result.warnings.push_back("no table: " + result.table.problem);
    result.timings_ms.emplace_back("total", since(run_start));
    return result;
  }

  start = Clock::now();
  std::vector<TabletopObject> segments;
  extraction_.setInputCloud(cloud);
  extraction_.setTable(result.table);
  extraction_.segment(segments);
  const std::size_t above = extraction_.getAboveTableIndices().size();
  extraction_.setInputCloud(typename PointCloud::ConstPtr());
  result.timings_ms.emplace_back("objects", since(start));
  std::ostringstream heights;
  heights << scene_.objects.min_height_m << " and " << scene_.objects.max_height_m;
  if (segments.empty())
    result.warnings.push_back("no object on the table (" + std::to_string(above) +
                              " points above its hull between " + heights.str() +
                              " m, no cluster of at least " +
                              std::to_string(scene_.objects.min_cluster_points) + ")");
  if (segments.size() > scene_.max_objects) {
    result.warnings.push_back(std::to_string(segments.size()) + " objects on the table; the " +
                              std::to_string(scene_.max_objects) +
                              " largest classified (max_objects), the smallest left out has " +
                              std::to_string(segments[scene_.max_objects].indices.size()) +
                              " points");
    segments.resize(scene_.max_objects);
  }
  for (std::size_t k = 0; k < segments.size(); ++k) {
    SceneObjectResult object;
    object.id = static_cast<int>(k);
    object.segment = std::move(segments[k]);
    object.frame = TableFrame::at(result.table.coefficients, object.segment.centroid,
                                  result.sensor_origin);
    result.objects.push_back(std::move(object));
  }

  start = Clock::now();
  const bool check = scene_.check_collisions && !result.objects.empty();
  if (check)
    buildObstacles(*cloud, result);
  result.timings_ms.emplace_back("obstacles", since(start));

  start = Clock::now();
  {
    scene_pipeline_detail::GraspSceneGuard guard(*objects_);
    for (auto& object : result.objects) {
      auto points = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
      points->resize(object.segment.indices.size());
      for (std::size_t k = 0; k < object.segment.indices.size(); ++k)
        (*points)[k].getVector3fMap() =
            object.frame.from_cloud * (*cloud)[object.segment.indices[k]].getVector3fMap();
      if (check) {
        GraspScene grasp_scene;
        grasp_scene.check = collision_check_;
        grasp_scene.to_scene = object.frame.to_cloud;
        grasp_scene.ignore_owner = object.id;
        objects_->setGraspScene(grasp_scene);
      }
      try {
        object.result = objects_->run(points, object.frame.sensor);
        object.classified = true;
      }
      catch (const InputError& e) {
        object.error = e.what();
        continue;
      }
      if (object.result.has_grasp) {
        object.grasp =
            object.result.grasp.transformed(Eigen::Affine3f(object.frame.to_cloud.matrix()));
        object.has_grasp = true;
      }
    }
  }
  result.timings_ms.emplace_back("classify", since(start));
  result.timings_ms.emplace_back("total", since(run_start));
  return result;
}

}  // namespace pcl_grasp
