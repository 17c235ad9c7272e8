#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/core/named_registry.h>
#include <pcl_grasp/grasping/bottle_grasp.h>
#include <pcl_grasp/grasping/grasp_estimator.h>
#include <pcl_grasp/grasping/hough_handle_grasp.h>
#include <pcl_grasp/grasping/mug_handle_grasp.h>
#include <pcl_grasp/grasping/plate_rim_grasp.h>

#include <utility>

namespace pcl_grasp
{
namespace
{
// Built on first use, so that a registration from another library's static initialiser cannot
// run before the map exists.
NamedRegistry<GraspEstimatorFactory>&
registry()
{
  static NamedRegistry<GraspEstimatorFactory> instance({
      {"bottle_side", []() { return std::make_shared<BottleGrasp>(); }},
      {"plate_rim", []() { return std::make_shared<PlateRimGrasp>(); }},
      {"mug_handle", []() { return std::make_shared<MugHandleGrasp>(); }},
      {"hough_handle", []() { return std::make_shared<HoughHandleGrasp>(); }},
  });
  return instance;
}
}  // namespace

void
registerGraspEstimator(const std::string& name, GraspEstimatorFactory factory)
{
  if (name.empty())
    throw ParameterError("registerGraspEstimator: the estimator name is empty");
  if (!factory)
    throw ParameterError("registerGraspEstimator: no factory given for \"" + name + "\"");
  registry().add(name, std::move(factory));
}

std::vector<std::string>
graspEstimatorNames()
{
  return registry().names();
}

GraspEstimator::Ptr
makeGraspEstimator(const std::string& name)
{
  const GraspEstimatorFactory factory = registry().find(name);
  if (!factory)
    throw ParameterError("makeGraspEstimator: unknown grasp estimator \"" + name +
                         "\"; known: " + registry().joinedNames());
  // Outside the lock: a factory may itself look up the registry.
  GraspEstimator::Ptr estimator = factory();
  if (!estimator)
    throw ParameterError("makeGraspEstimator: the factory of \"" + name + "\" returned null");
  return estimator;
}

}  // namespace pcl_grasp
