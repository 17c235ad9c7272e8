#include <pcl_grasp/errors.h>
#include <pcl_grasp/grasping/bottle_grasp.h>
#include <pcl_grasp/grasping/grasp_estimator.h>
#include <pcl_grasp/grasping/hough_handle_grasp.h>
#include <pcl_grasp/grasping/mug_handle_grasp.h>
#include <pcl_grasp/grasping/plate_rim_grasp.h>

#include <map>
#include <mutex>
#include <utility>

namespace pcl_grasp
{
namespace
{
struct Registry
{
  std::mutex mutex;
  std::map<std::string, GraspEstimatorFactory> factories;
};

// Built on first use, so that a registration from another library's static initialiser cannot
// run before the map exists.
Registry&
registry()
{
  static Registry instance;
  static std::once_flag built_ins;
  std::call_once(built_ins, []() {
    instance.factories["bottle_side"] = []() { return std::make_shared<BottleGrasp>(); };
    instance.factories["plate_rim"] = []() { return std::make_shared<PlateRimGrasp>(); };
    instance.factories["mug_handle"] = []() { return std::make_shared<MugHandleGrasp>(); };
    instance.factories["hough_handle"] = []() { return std::make_shared<HoughHandleGrasp>(); };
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
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.factories[name] = std::move(factory);
}

std::vector<std::string>
graspEstimatorNames()
{
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  std::vector<std::string> names;
  names.reserve(r.factories.size());
  for (const auto& entry : r.factories)
    names.push_back(entry.first);
  return names;
}

GraspEstimator::Ptr
makeGraspEstimator(const std::string& name)
{
  GraspEstimatorFactory factory;
  {
    Registry& r = registry();
    std::lock_guard<std::mutex> lock(r.mutex);
    const auto found = r.factories.find(name);
    if (found == r.factories.end()) {
      std::string known;
      for (const auto& entry : r.factories)
        known += (known.empty() ? "" : ", ") + entry.first;
      throw ParameterError("makeGraspEstimator: unknown grasp estimator \"" + name +
                           "\"; known: " + known);
    }
    factory = found->second;
  }
  // Outside the lock: a factory may itself look up the registry.
  GraspEstimator::Ptr estimator = factory();
  if (!estimator)
    throw ParameterError("makeGraspEstimator: the factory of \"" + name + "\" returned null");
  return estimator;
}

}  // namespace pcl_grasp
