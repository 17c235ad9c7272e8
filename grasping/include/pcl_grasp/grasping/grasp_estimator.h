#pragma once

#include <pcl_grasp/grasping/grasp.h>
#include <pcl_grasp/grasping/gripper_model.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace pcl_grasp
{
/** What a grasp estimator gets: the object in the frame UprightAlignment gives (+Z up, base on
 * z = 0, centred on the Z axis, principal horizontal axis along X), the class it was given, the
 * gripper, and the sensor position in that frame if known. */
struct GraspRequest
{
  pcl::PointCloud<pcl::PointXYZ>::ConstPtr cloud;
  std::string object_class;
  GripperModel gripper;
  std::optional<Eigen::Vector3f> sensor_origin;
};

/** One grasp strategy. estimate() returns the grasp in the request's (aligned) frame; a grasp the
 * strategy knows to be infeasible comes back with feasible = false and a warning saying why, and
 * input it cannot use at all (too few points, no handle found where one is needed) is an
 * InputError naming the estimator. Implementations are not thread-safe. */
class GraspEstimator
{
public:
  using Ptr = std::shared_ptr<GraspEstimator>;

  virtual ~GraspEstimator() = default;

  /** Registry name, e.g. "bottle_side". */
  virtual std::string
  name() const = 0;

  virtual Grasp
  estimate(const GraspRequest& request) = 0;

  /** The grasps to try in turn when the scene rejects the one before (GraspPlanner with a
   * GraspScene): the first is estimate()'s, the others alternatives of the same strategy (another
   * side of the object). The default is estimate()'s grasp alone. Throws as estimate(). */
  virtual std::vector<Grasp>
  candidates(const GraspRequest& request)
  {
    return {estimate(request)};
  }
};

using GraspEstimatorFactory = std::function<GraspEstimator::Ptr()>;

/** Adds (or replaces) an estimator under name, so a pipeline configuration can name it. Throws
 * ParameterError for an empty name. */
void
registerGraspEstimator(const std::string& name, GraspEstimatorFactory factory);

/** Sorted names; built in: "bottle_side", "plate_rim", "mug_handle", "hough_handle". */
std::vector<std::string>
graspEstimatorNames();

/** A new estimator with default parameters; ParameterError naming the unknown name and listing the
 * known ones. */
GraspEstimator::Ptr
makeGraspEstimator(const std::string& name);

}  // namespace pcl_grasp
