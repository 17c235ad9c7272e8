#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/core/named_registry.h>
#include <pcl_grasp/features/concatenated_signature_estimator.h>
#include <pcl_grasp/features/esf_signature_estimator.h>
#include <pcl_grasp/features/radial_profile_signature_estimator.h>
#include <pcl_grasp/features/shape_signature_estimator.h>
#include <pcl_grasp/features/signature_estimator.h>
#include <pcl_grasp/features/vfh_signature_estimator.h>

#include <utility>

namespace pcl_grasp
{
namespace
{
// Built on first use, so that a registration from another library's static initialiser cannot
// run before the map exists.
NamedRegistry<SignatureFactory>&
registry()
{
  static NamedRegistry<SignatureFactory> instance({
      {"ours", []() { return std::make_shared<ShapeSignatureEstimator>(); }},
      {"esf", []() { return std::make_shared<EsfSignatureEstimator>(); }},
      {"vfh", []() { return std::make_shared<VfhSignatureEstimator>(); }},
      {"profile", []() { return std::make_shared<RadialProfileSignatureEstimator>(); }},
  });
  return instance;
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
  registry().add(name, std::move(factory));
}

std::vector<std::string>
signatureEstimatorNames()
{
  return registry().names();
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
  for (const auto& part : parts) {
    SignatureFactory factory = registry().find(part);
    if (!factory)
      throw ParameterError((part.empty() ? "empty signature name in \"" + name + "\""
                                         : "unknown signature \"" + part + "\"" +
                                               (parts.size() > 1 ? " in \"" + name + "\"" : "")) +
                           "; known: " + registry().joinedNames());
    factories.push_back(std::move(factory));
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
