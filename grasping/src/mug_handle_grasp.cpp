#include <pcl_grasp/grasping/mug_handle_grasp.h>

#include "grasp_geometry.h"

#include <pcl/point_types.h>

namespace pcl_grasp
{
MugHandleGrasp::MugHandleGrasp() : MugHandleGrasp(Parameters{}) {}

MugHandleGrasp::MugHandleGrasp(const Parameters& parameters) : parameters_(parameters)
{
  using grasp_detail::text;
  estimation_.setParameters(parameters.cylinder);
  if (parameters.min_handle_points < 1)
    throw ParameterError("MugHandleGrasp: min_handle_points (" +
                         std::to_string(parameters.min_handle_points) + ") must be >= 1");
  if (!(parameters.min_handle_fraction >= 0.f && parameters.min_handle_fraction <= 1.f))
    throw ParameterError("MugHandleGrasp: min_handle_fraction (" +
                         text(parameters.min_handle_fraction) + ") must lie in [0, 1]");
  grasp_detail::checkBarHalfHeightFraction("MugHandleGrasp", parameters.bar_half_height_fraction);
  grasp_detail::checkMaxBarFraction("MugHandleGrasp", parameters.max_bar_fraction);
  if (!(std::isfinite(parameters.bar_clearance) && parameters.bar_clearance >= 0.f))
    throw ParameterError("MugHandleGrasp: bar_clearance (" +
                         grasp_detail::text(parameters.bar_clearance) +
                         ") must be finite and >= 0");
}

Grasp
MugHandleGrasp::estimate(const GraspRequest& request)
{
  using namespace grasp_detail;
  const std::string estimator = name();
  pcl::PointCloud<pcl::Histogram<1>> value;
  const std::vector<Eigen::Vector3f> points =
      runHandleEstimation(estimation_, request, estimator, value);
  const pcl::Indices& indices = estimation_.getHandleIndices();
  const std::size_t needed = std::max<std::size_t>(
      static_cast<std::size_t>(parameters_.min_handle_points),
      static_cast<std::size_t>(std::ceil(parameters_.min_handle_fraction * points.size())));
  if (indices.size() < needed)
    throw InputError(estimator + ": no handle found (" + std::to_string(indices.size()) +
                     " points outside the cylinder's shell, fewer than " + std::to_string(needed) +
                     ")");

  const float radius = static_cast<float>(estimation_.getRadius());
  auto frame_at = [&](const Eigen::Vector3f& position) {
    const Eigen::Vector3f axis_point = estimation_.getAxisPoint().cast<float>();
    Eigen::Vector3f approach = horizontal(axis_point - position);
    if (approach.isZero())
      approach = horizontal(-estimation_.getSymmetryDirection().cast<float>());
    if (approach.isZero())
      throw InputError(estimator + ": the handle lies on the cylinder's axis");
    return horizontalFrame(approach);
  };
  const BarLimits limits{parameters_.max_bar_fraction * 2.f * radius,
                         "max_bar_fraction of the cylinder's diameter", parameters_.bar_clearance};
  return handleBarGrasp(request, estimator, indices, parameters_.bar_half_height_fraction * radius,
                        frame_at, value[0].histogram[0], limits);
}

}  // namespace pcl_grasp
