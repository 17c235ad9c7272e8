#pragma once

#include <pcl_grasp/features/signature_estimator.h>

#include <memory>
#include <string>
#include <vector>

namespace pcl_grasp
{
/** Several signatures side by side as one: name "a+b", the parts' entry names and values in
 * order, configurations joined with " + ". Entry names are not prefixed: each part's names are
 * unique already (esf_000, vfh_000, axis_ratio_...). An input error of any part is the error of
 * the whole. */
class ConcatenatedSignatureEstimator : public SignatureEstimator
{
public:
  using Ptr = std::shared_ptr<ConcatenatedSignatureEstimator>;
  using ConstPtr = std::shared_ptr<const ConcatenatedSignatureEstimator>;

  /** Throws ParameterError for no parts or a null part. */
  explicit ConcatenatedSignatureEstimator(std::vector<SignatureEstimator::Ptr> parts);

  const std::vector<SignatureEstimator::Ptr>&
  getParts() const
  {
    return parts_;
  }

  std::string
  name() const override;

  std::vector<std::string>
  entryNames() const override;

  std::string
  configuration() const override;

  std::vector<float>
  compute(const Cloud& cloud) override;

private:
  std::vector<SignatureEstimator::Ptr> parts_;
};

}  // namespace pcl_grasp
