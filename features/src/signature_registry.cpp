#include <pcl_grasp/errors.h>
#include <pcl_grasp/features/concatenated_signature_estimator.h>
#include <pcl_grasp/features/esf_signature_estimator.h>
#include <pcl_grasp/features/shape_signature_estimator.h>
#include <pcl_grasp/features/signature_estimator.h>
#include <pcl_grasp/features/vfh_signature_estimator.h>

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
  std::map<std::string, SignatureFactory> factories;
};

// Built on first use, so that a registration from another library's static initialiser cannot
// run before the map exists.
Registry&
registry()
{
  static Registry instance;
  static std::once_flag built_ins;
  std::call_once(built_ins, []() {
    instance.factories["ours"] = []() { return std::make_shared<ShapeSignatureEstimator>(); };
    instance.factories["esf"] = []() { return std::make_shared<EsfSignatureEstimator>(); };
    instance.factories["vfh"] = []() { return std::make_shared<VfhSignatureEstimator>(); };
  });
  return instance;
}

std::string
knownNames(const std::map<std::string, SignatureFactory>& factories)
{
  std::string joined;
  for (const auto& entry : factories)
    joined += (joined.empty() ? "" : ", ") + entry.first;
  return joined;
}
}  // namespace

void
registerSignatureEstimator(const std::string& name, SignatureFactory factory)
{
  if (name.empty())
    throw ParameterError("registerSignatureEstimator: the signature name is empty");
  if (name.find('+') != std::string::npos)
    throw ParameterError("registerSignatureEstimator: signature name \"" + name +
                         "\" contains '+', which joins names in a concatenation");
  if (!factory)
    throw ParameterError("registerSignatureEstimator: no factory given for \"" + name + "\"");
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.factories[name] = std::move(factory);
}

std::vector<std::string>
signatureEstimatorNames()
{
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  std::vector<std::string> names;
  names.reserve(r.factories.size());
  for (const auto& entry : r.factories)
    names.push_back(entry.first);
  return names;
}

SignatureEstimator::Ptr
makeSignatureEstimator(const std::string& name)
{
  std::vector<std::string> parts;
  for (std::size_t begin = 0;;) {
    const std::size_t end = name.find('+', begin);
    parts.push_back(name.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
    if (end == std::string::npos)
      break;
    begin = end + 1;
  }

  std::vector<SignatureFactory> factories;
  {
    Registry& r = registry();
    std::lock_guard<std::mutex> lock(r.mutex);
    for (const auto& part : parts) {
      const auto found = r.factories.find(part);
      if (found == r.factories.end())
        throw ParameterError(
            (part.empty() ? "empty signature name in \"" + name + "\""
                          : "unknown signature \"" + part + "\"" +
                                (parts.size() > 1 ? " in \"" + name + "\"" : "")) +
            "; known: " + knownNames(r.factories));
      factories.push_back(found->second);
    }
  }
  // Factories run outside the lock: one may itself call the registry.
  std::vector<SignatureEstimator::Ptr> estimators;
  for (std::size_t i = 0; i < factories.size(); ++i) {
    auto estimator = factories[i]();
    if (!estimator)
      throw ParameterError("the factory of signature \"" + parts[i] + "\" returned no estimator");
    estimators.push_back(std::move(estimator));
  }
  if (estimators.size() == 1)
    return estimators.front();
  return std::make_shared<ConcatenatedSignatureEstimator>(std::move(estimators));
}

}  // namespace pcl_grasp
