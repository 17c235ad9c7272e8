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
  if (!(parameters.bar_half_height_fraction > 0.f && parameters.bar_half_height_fraction <= 10.f))
    throw ParameterError("MugHandleGrasp: bar_half_height_fraction (" +
                         text(parameters.bar_half_height_fraction) + ") must lie in (0, 10]");
}

Grasp
MugHandleGrasp::estimate(const GraspRequest& request)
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
  const std::size_t needed = std::max<std::size_t>(
      static_cast<std::size_t>(parameters_.min_handle_points),
      static_cast<std::size_t>(std::ceil(parameters_.min_handle_fraction * points.size())));
  if (indices.size() < needed)
    throw InputError(estimator + ": no handle found (" + std::to_string(indices.size()) +
                     " points outside the cylinder's shell, fewer than " + std::to_string(needed) +
                     ")");

  std::vector<Eigen::Vector3f> handle;
  handle.reserve(indices.size());
  for (const auto index : indices)
    handle.push_back((*request.cloud)[index].getVector3fMap());

  const float radius = static_cast<float>(estimation_.getRadius());
  Grasp grasp;
  grasp.strategy = estimator;
  grasp.object_class = request.object_class;
  grasp.position = handleBarPoint(handle, parameters_.bar_half_height_fraction * radius);
  const Eigen::Vector3f axis_point = estimation_.getAxisPoint().cast<float>();
  Eigen::Vector3f approach = horizontal(axis_point - grasp.position);
  if (approach.isZero())
    approach = horizontal(-estimation_.getSymmetryDirection().cast<float>());
  if (approach.isZero())
    throw InputError(estimator + ": the handle lies on the cylinder's axis");
  grasp.frame = horizontalFrame(approach);
  const auto [lo, hi] = extentAlong(handle, grasp.closing());
  grasp.width = hi - lo;
  grasp.score = value[0].histogram[0];
  checkOpening(grasp, request.gripper, "the handle");
  if (!grasp.feasible)
    grasp.score = 0.f;
  return grasp;
}

}  // namespace pcl_grasp
