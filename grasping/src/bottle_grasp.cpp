#include <pcl_grasp/grasping/bottle_grasp.h>

#include "grasp_geometry.h"

namespace pcl_grasp
{
BottleGrasp::BottleGrasp() : BottleGrasp(Parameters{}) {}

BottleGrasp::BottleGrasp(const Parameters& parameters) : parameters_(parameters)
{
  if (!parameters.reference_point.allFinite())
    throw ParameterError("BottleGrasp: reference_point must be finite");
  if (parameters.reference_relative_to_centroid && !(parameters.reference_point.norm() > 0.f))
    throw ParameterError(
        "BottleGrasp: reference_point must be non-zero when relative to the centroid");
  if (!(parameters.slab_half_height_fraction > 0.f && parameters.slab_half_height_fraction <= 0.5f))
    throw ParameterError("BottleGrasp: slab_half_height_fraction (" +
                         grasp_detail::text(parameters.slab_half_height_fraction) +
                         ") must lie in (0, 0.5]");
}

Grasp
BottleGrasp::estimate(const GraspRequest& request)
{
  using namespace grasp_detail;
  const std::string estimator = name();
  const std::vector<Eigen::Vector3f> points = finitePoints(request, estimator, kMinPoints);
  const Eigen::Vector3f centroid = mean(points);
  const auto [z_min, z_max] = extentAlong(points, Eigen::Vector3f::UnitZ());
  const float height = z_max - z_min;
  if (!(height > 0.f))
    throw InputError(estimator + ": the object has no height (all points at z = " + text(z_min) +
                     ")");

  Grasp grasp;
  grasp.strategy = estimator;
  grasp.object_class = request.object_class;
  grasp.position = centroid;
  if (parameters_.height == Height::mid_height)
    grasp.position.z() = 0.5f * (z_min + z_max);

  Eigen::Vector3f approach = Eigen::Vector3f::Zero();
  if (parameters_.use_sensor_origin && request.sensor_origin) {
    approach = horizontal(grasp.position - *request.sensor_origin);
    if (approach.isZero())
      grasp.warnings.push_back(estimator +
                               ": the sensor is straight above the object; approached from the "
                               "reference point instead");
  }
  if (approach.isZero()) {
    const Eigen::Vector2f reference = parameters_.reference_relative_to_centroid
                                          ? Eigen::Vector2f(centroid.head<2>() +
                                                            parameters_.reference_point)
                                          : parameters_.reference_point;
    approach = horizontal(grasp.position - Eigen::Vector3f(reference.x(), reference.y(), 0.f));
    if (approach.isZero()) {
      grasp.warnings.push_back(estimator +
                               ": the reference point is on the object's axis; approached along "
                               "-X instead");
      approach = -Eigen::Vector3f::UnitX();
    }
  }
  grasp.frame = horizontalFrame(approach);

  const float half_slab = parameters_.slab_half_height_fraction * height;
  std::vector<Eigen::Vector3f> slab;
  for (const auto& p : points)
    if (std::abs(p.z() - grasp.position.z()) <= half_slab)
      slab.push_back(p);
  if (slab.size() < 2)
    throw InputError(estimator + ": fewer than 2 points within " + text(half_slab) +
                     " of the grasp height " + text(grasp.position.z()));
  const auto [lo, hi] = extentAlong(slab, grasp.closing());
  grasp.width = hi - lo;
  grasp.score = 1.f;
  checkOpening(grasp, request.gripper, "the object");
  if (!grasp.feasible)
    grasp.score = 0.f;
  return grasp;
}

}  // namespace pcl_grasp
