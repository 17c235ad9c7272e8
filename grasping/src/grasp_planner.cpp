#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/grasping/grasp_planner.h>

#include <utility>

namespace pcl_grasp
{
namespace
{
std::string
joined(const std::vector<std::string>& parts, const std::string& separator)
{
  std::string text;
  for (const auto& part : parts)
    text += (text.empty() ? "" : separator) + part;
  return text;
}

/** "<strategy>: why" with the strategy's own prefix dropped from why, if present. */
std::string
reason(const std::string& strategy, const std::string& why)
{
  const std::string prefix = strategy + ": ";
  return prefix + (why.compare(0, prefix.size(), prefix) == 0 ? why.substr(prefix.size()) : why);
}
}  // namespace

GraspPlan
GraspPlan::defaults()
{
  GraspPlan plan;
  plan.strategies = {{"bottle", {"bottle_side"}},
                     {"plate", {"plate_rim", "bottle_side"}},
                     {"mug", {"mug_handle", "hough_handle", "bottle_side"}},
                     {"unknown", {"bottle_side"}}};
  return plan;
}

GraspPlanner::GraspPlanner(const GraspPlan& plan) : plan_(plan)
{
  plan_.gripper.validate();
  for (const auto& [object_class, names] : plan_.strategies) {
    if (names.empty())
      throw ParameterError("GraspPlanner: class \"" + object_class + "\" has no strategies");
    auto& estimators = estimators_[object_class];
    for (const auto& name : names)
      estimators.push_back(makeGraspEstimator(name));
  }
}

Grasp
GraspPlanner::plan(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& aligned_cloud,
                   const std::string& object_class,
                   const std::optional<Eigen::Vector3f>& sensor_origin)
{
  return plan(aligned_cloud, object_class, sensor_origin, GraspScene{});
}

Grasp
GraspPlanner::plan(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& aligned_cloud,
                   const std::string& object_class,
                   const std::optional<Eigen::Vector3f>& sensor_origin, const GraspScene& scene)
{
  if (!aligned_cloud)
    throw InputError("GraspPlanner: no input cloud");
  auto found = estimators_.find(object_class);
  if (found == estimators_.end())
    found = estimators_.find("unknown");
  if (found == estimators_.end())
    throw ParameterError("GraspPlanner: the plan lists no strategies for class \"" +
                         object_class + "\" and has no \"unknown\" entry");
  const std::vector<GraspEstimator::Ptr>& estimators = found->second;

  GraspRequest request{aligned_cloud, object_class, plan_.gripper, sensor_origin};
  std::vector<std::string> warnings, errors;
  std::optional<Grasp> first_infeasible, first_colliding;
  for (std::size_t i = 0; i < estimators.size(); ++i) {
    const std::string strategy = estimators[i]->name();
    const std::string next =
        i + 1 < estimators.size() ? "; fell back to " + estimators[i + 1]->name() : "";
    std::vector<Grasp> candidates;
    try {
      // Without a scene nothing can reject the first grasp: its alternatives are not needed.
      if (scene.check)
        candidates = estimators[i]->candidates(request);
      else
        candidates.push_back(estimators[i]->estimate(request));
    }
    catch (const InputError& error) {
      errors.push_back(reason(strategy, error.what()));
      warnings.push_back(errors.back() + next);
      continue;
    }
    std::vector<std::string> rejected;
    for (Grasp& grasp : candidates) {
      grasp.object_class = object_class;
      if (grasp.strategy.empty())
        grasp.strategy = strategy;
      if (!grasp.feasible) {
        if (&grasp != &candidates.front())
          continue;  // an alternative the strategy itself rules out
        std::vector<std::string> why;
        for (const auto& warning : grasp.warnings)
          why.push_back(reason(strategy, warning).substr(strategy.size() + 2));
        warnings.push_back(strategy + ": " + (why.empty() ? "infeasible" : joined(why, "; ")) +
                           next);
        if (!first_infeasible) {
          first_infeasible = std::move(grasp);
          first_infeasible->warnings.clear();
        }
        break;
      }
      if (scene.check) {
        const SceneCollision collision =
            scene.check->check(grasp, scene.to_scene, scene.ignore_owner);
        if (collision.collides) {
          rejected.push_back(collision.describe());
          if (!first_colliding) {
            first_colliding = grasp;
            first_colliding->warnings.clear();
          }
          continue;
        }
      }
      for (const auto& why : rejected)
        warnings.push_back(strategy + ": scene: " + why + "; tried its next candidate");
      grasp.warnings.insert(grasp.warnings.begin(), warnings.begin(), warnings.end());
      return grasp;
    }
    if (!rejected.empty())
      warnings.push_back(strategy + ": scene: every candidate collides (" +
                         joined(rejected, "; ") + ")" + next);
  }
  // A grasp that meets the scene is worse than one its strategy doubts: it cannot be executed.
  std::optional<Grasp>& fallback = first_infeasible ? first_infeasible : first_colliding;
  if (fallback) {
    fallback->feasible = false;
    fallback->warnings = warnings;
    return *fallback;
  }
  throw InputError("GraspPlanner: no strategy for class \"" + object_class +
                   "\" found a grasp: " + joined(errors, "; "));
}

}  // namespace pcl_grasp
