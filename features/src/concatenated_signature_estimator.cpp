#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/features/concatenated_signature_estimator.h>

#include <utility>

namespace pcl_grasp
{
ConcatenatedSignatureEstimator::ConcatenatedSignatureEstimator(
    std::vector<SignatureEstimator::Ptr> parts)
  : parts_(std::move(parts))
{
  if (parts_.empty())
    throw ParameterError("ConcatenatedSignatureEstimator: no parts given");
  for (std::size_t i = 0; i < parts_.size(); ++i)
    if (!parts_[i])
      throw ParameterError("ConcatenatedSignatureEstimator: part " + std::to_string(i) +
                           " is null");
}

std::string
ConcatenatedSignatureEstimator::name() const
{
  std::string joined;
  for (const auto& part : parts_)
    joined += (joined.empty() ? "" : "+") + part->name();
  return joined;
}

std::vector<std::string>
ConcatenatedSignatureEstimator::entryNames() const
{
  std::vector<std::string> names;
  for (const auto& part : parts_) {
    const auto part_names = part->entryNames();
    names.insert(names.end(), part_names.begin(), part_names.end());
  }
  return names;
}

std::string
ConcatenatedSignatureEstimator::configuration() const
{
  std::string joined;
  for (std::size_t i = 0; i < parts_.size(); ++i)
    joined += (i == 0 ? "" : " + ") + parts_[i]->configuration();
  return joined;
}

std::vector<float>
ConcatenatedSignatureEstimator::compute(const Cloud& cloud)
{
  std::vector<float> values;
  for (const auto& part : parts_) {
    const auto part_values = part->compute(cloud);
    if (part_values.size() != part->size())
      throw InputError("ConcatenatedSignatureEstimator: " + part->name() + " gave " +
                       std::to_string(part_values.size()) + " values, " +
                       std::to_string(part->size()) + " expected");
    values.insert(values.end(), part_values.begin(), part_values.end());
  }
  return values;
}

}  // namespace pcl_grasp
