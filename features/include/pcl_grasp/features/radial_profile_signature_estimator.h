#pragma once

#include <pcl_grasp/features/radial_profile_estimation.h>
#include <pcl_grasp/features/signature_estimator.h>

#include <string>
#include <vector>

namespace pcl_grasp
{
/** RadialProfileEstimation on pcl::PointXYZ as a signature plugin, registry name "profile"
 * (9 values: profile_radius_ratio, profile_radius_0..3, profile_spread_0..3). Concatenated with
 * ours ("ours+profile") it is the shipped model's signature. */
class RadialProfileSignatureEstimator : public SignatureEstimator
{
public:
  using Estimation = RadialProfileEstimation<pcl::PointXYZ>;

  /** Throws ParameterError (naming the field) for invalid parameters. */
  explicit RadialProfileSignatureEstimator(const Estimation::Parameters& parameters = {});

  std::string
  name() const override;

  std::vector<std::string>
  entryNames() const override;

  std::string
  configuration() const override;

  std::vector<float>
  compute(const Cloud& cloud) override;

private:
  Estimation estimation_;
};

}  // namespace pcl_grasp
