#include <pcl_grasp/grasping/hough_handle_grasp.h>

#include "grasp_geometry.h"

#include <pcl/point_types.h>

namespace pcl_grasp
{
HoughHandleGrasp::HoughHandleGrasp() : HoughHandleGrasp(Parameters{}) {}

HoughHandleGrasp::HoughHandleGrasp(const Parameters& parameters) : parameters_(parameters)
{
  using grasp_detail::text;
  estimation_.setParameters(parameters.hough);
  if (parameters.min_handle_points < 1)
    throw ParameterError("HoughHandleGrasp: min_handle_points (" +
                         std::to_string(parameters.min_handle_points) + ") must be >= 1");
  if (!(parameters.bar_half_height_fraction > 0.f && parameters.bar_half_height_fraction <= 10.f))
    throw ParameterError("HoughHandleGrasp: bar_half_height_fraction (" +
                         text(parameters.bar_half_height_fraction) + ") must lie in (0, 10]");
}

Grasp
HoughHandleGrasp::estimate(const GraspRequest& request)
{
  using namespace grasp_detail;
  const std::string estimator = name();
  const std::vector<Eigen::Vector3f> points =
      finitePoints(request, estimator, Estimation::kMinPoints);

  estimation_.setInputCloud(request.cloud);
  pcl::PointCloud<pcl::Histogram<1>> value;
  try {
    estimation_.compute(value);
  }
  catch (const InputError& error) {
    throw InputError(estimator + ": " + error.what());
  }
  const pcl::Indices& indices = estimation_.getHandleIndices();
  const std::size_t needed = static_cast<std::size_t>(parameters_.min_handle_points);
  if (!estimation_.hasHandle() || indices.size() < needed)
    throw InputError(estimator + ": no handle found (" + std::to_string(indices.size()) +
                     " points outside the boundary lines, fewer than " + std::to_string(needed) +
                     ", or no asymmetric projection)");

  std::vector<Eigen::Vector3f> handle;
  handle.reserve(indices.size());
  for (const auto index : indices)
    handle.push_back((*request.cloud)[index].getVector3fMap());

  const Eigen::Vector3f centroid = estimation_.getCentroid().cast<float>();
  float half_extent = 0.f;
  for (const auto& p : points)
    half_extent = std::max(
        {half_extent, std::abs(p.x() - centroid.x()), std::abs(p.y() - centroid.y())});

  Grasp grasp;
  grasp.strategy = estimator;
  grasp.object_class = request.object_class;
  grasp.position = handleBarPoint(handle, parameters_.bar_half_height_fraction * half_extent);
  const Eigen::Vector3f approach = estimation_.getApproachDirection().cast<float>();
  const Eigen::Vector3f closing = horizontal(approach).isZero()
                                      ? Eigen::Vector3f(Eigen::Vector3f::UnitX())
                                      : Eigen::Vector3f(Eigen::Vector3f::UnitZ().cross(approach));
  grasp.frame = Grasp::makeFrame(approach, closing);
  const auto [lo, hi] = extentAlong(handle, grasp.closing());
  grasp.width = hi - lo;
  grasp.score = value[0].histogram[0];
  checkOpening(grasp, request.gripper, "the handle");
  if (!grasp.feasible)
    grasp.score = 0.f;
  return grasp;
}

}  // namespace pcl_grasp
