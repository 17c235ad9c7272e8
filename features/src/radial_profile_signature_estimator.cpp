#include <pcl_grasp/features/radial_profile_signature_estimator.h>

#include <pcl/point_cloud.h>

#include <iomanip>
#include <limits>
#include <sstream>

namespace pcl_grasp
{
RadialProfileSignatureEstimator::RadialProfileSignatureEstimator(
    const Estimation::Parameters& parameters)
{
  estimation_.setParameters(parameters);
}

std::string
RadialProfileSignatureEstimator::name() const
{
  return "profile";
}

std::vector<std::string>
RadialProfileSignatureEstimator::entryNames() const
{
  std::vector<std::string> names = {"profile_radius_ratio"};
  for (std::size_t k = 0; k < Estimation::kSlices; ++k)
    names.push_back("profile_radius_" + std::to_string(k));
  for (std::size_t k = 0; k < Estimation::kSlices; ++k)
    names.push_back("profile_spread_" + std::to_string(k));
  return names;
}

std::string
RadialProfileSignatureEstimator::configuration() const
{
  const auto& p = estimation_.getParameters();
  std::ostringstream text;
  text << std::setprecision(std::numeric_limits<double>::max_digits10) << "profile trim_fraction="
       << p.trim_fraction << " min_slice_points=" << p.min_slice_points
       << " max_ratio=" << p.max_ratio;
  return text.str();
}

std::vector<float>
RadialProfileSignatureEstimator::compute(const Cloud& cloud)
{
  // The estimation only reads the cloud during compute(); a non-owning pointer avoids a copy.
  estimation_.setInputCloud(Cloud::ConstPtr(&cloud, [](const Cloud*) {}));
  pcl::PointCloud<pcl::Histogram<Estimation::kSize>> output;
  estimation_.compute(output);
  estimation_.setInputCloud(nullptr);
  const auto& values = output[0].histogram;
  return std::vector<float>(std::begin(values), std::end(values));
}

}  // namespace pcl_grasp
