#pragma once

#include <pcl_grasp/grasping/grasp_estimator.h>
#include <pcl_grasp/grasping/scene_collision_check.h>

#include <map>
#include <string>
#include <vector>

namespace pcl_grasp
{
/** Which strategies to try for each class, in order. The first that returns a feasible grasp
 * wins; each one skipped (InputError or infeasible) adds a warning "<strategy>: <why>; fell back to
 * <next>". If none is feasible, the first infeasible grasp is returned, flagged. If every strategy
 * throws, plan() throws InputError listing each strategy's message.
 *
 * With a scene (GraspScene), a feasible grasp must also clear it (SceneCollisionCheck): one that
 * collides is rejected and the strategy's next candidate (GraspEstimator::candidates) is tried,
 * then the next strategy; each rejection adds a warning "<strategy>: scene: <what it meets>". If
 * every feasible candidate collides, the first of them is returned flagged infeasible. */
struct GraspPlan
{
  /** Defaults: bottle: bottle_side; plate: plate_rim, bottle_side; mug: mug_handle,
   * hough_handle, bottle_side; unknown: bottle_side. */
  std::map<std::string, std::vector<std::string>> strategies;
  GripperModel gripper;

  static GraspPlan
  defaults();
};

class GraspPlanner
{
public:
  /** Builds the estimators by name (makeGraspEstimator); ParameterError for an unknown one or a
   * class without strategies. */
  explicit GraspPlanner(const GraspPlan& plan = GraspPlan::defaults());

  /** The grasp for an object of object_class, in the request's frame (the aligned frame). A class
   * the plan does not list uses the "unknown" entry. */
  Grasp
  plan(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& aligned_cloud,
       const std::string& object_class,
       const std::optional<Eigen::Vector3f>& sensor_origin = std::nullopt);

  /** As plan(), each feasible grasp also checked against the scene (null scene.check: none). */
  Grasp
  plan(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& aligned_cloud,
       const std::string& object_class, const std::optional<Eigen::Vector3f>& sensor_origin,
       const GraspScene& scene);

  const GraspPlan&
  getPlan() const
  {
    return plan_;
  }

private:
  GraspPlan plan_;
  std::map<std::string, std::vector<GraspEstimator::Ptr>> estimators_;
};

}  // namespace pcl_grasp
