#include <pcl_grasp/grasping/hough_handle_grasp.h>

#include "grasp_geometry.h"

#include <pcl/point_types.h>

namespace pcl_grasp
{
HoughHandleGrasp::HoughHandleGrasp() : HoughHandleGrasp(Parameters{}) {}

HoughHandleGrasp::HoughHandleGrasp(const Parameters& parameters) : parameters_(parameters)
{
  estimation_.setParameters(parameters.hough);
  if (parameters.min_handle_points < 1)
    throw ParameterError("HoughHandleGrasp: min_handle_points (" +
                         std::to_string(parameters.min_handle_points) + ") must be >= 1");
  grasp_detail::checkBarHalfHeightFraction("HoughHandleGrasp", parameters.bar_half_height_fraction);
  grasp_detail::checkMaxBarFraction("HoughHandleGrasp", parameters.max_bar_fraction);
  if (!(std::isfinite(parameters.bar_clearance) && parameters.bar_clearance >= 0.f))
    throw ParameterError("HoughHandleGrasp: bar_clearance (" +
                         grasp_detail::text(parameters.bar_clearance) +
                         ") must be finite and >= 0");
}

Grasp
HoughHandleGrasp::estimate(const GraspRequest& request)
{
  using namespace grasp_detail;
  const std::string estimator = name();
  const std::size_t needed = static_cast<std::size_t>(parameters_.min_handle_points);
  pcl::PointCloud<pcl::Histogram<1>> value;
  const std::vector<Eigen::Vector3f> points =
      runHandleEstimation(estimation_, request, estimator, value);
  const pcl::Indices& indices = estimation_.getHandleIndices();
  if (!estimation_.hasHandle() || indices.size() < needed)
    throw InputError(estimator + ": no handle found (" + std::to_string(indices.size()) +
                     " points outside the boundary lines, fewer than " + std::to_string(needed) +
                     ", or no asymmetric projection)");

  const Eigen::Vector3f centroid = estimation_.getCentroid().cast<float>();
  float half_extent = 0.f;
  for (const auto& p : points)
    half_extent = std::max(
        {half_extent, std::abs(p.x() - centroid.x()), std::abs(p.y() - centroid.y())});

  const Eigen::Vector3f approach = estimation_.getApproachDirection().cast<float>();
  auto frame_at = [&approach](const Eigen::Vector3f&) {
    const Eigen::Vector3f closing = horizontal(approach).isZero()
                                        ? Eigen::Vector3f(Eigen::Vector3f::UnitX())
                                        : Eigen::Vector3f(Eigen::Vector3f::UnitZ().cross(approach));
    return Grasp::makeFrame(approach, closing);
  };
  const BarLimits limits{parameters_.max_bar_fraction * 2.f * half_extent,
                         "max_bar_fraction of the object's width", parameters_.bar_clearance};
  return handleBarGrasp(request, estimator, indices,
                        parameters_.bar_half_height_fraction * half_extent, frame_at,
                        value[0].histogram[0], limits);
}

}  // namespace pcl_grasp
