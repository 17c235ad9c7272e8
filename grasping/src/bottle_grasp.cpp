#include <pcl_grasp/grasping/bottle_grasp.h>

#include "grasp_geometry.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace pcl_grasp
{
BottleGrasp::Parameters
BottleGrasp::paperParameters()
{
  Parameters parameters;
  parameters.placement = Placement::centroid;
  return parameters;
}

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
  if (!(parameters.max_depth_fraction > 0.f && parameters.max_depth_fraction <= 1.f))
    throw ParameterError("BottleGrasp: max_depth_fraction (" +
                         grasp_detail::text(parameters.max_depth_fraction) +
                         ") must lie in (0, 1]");
  for (const float yaw : parameters.alternative_yaws_deg)
    if (!(std::isfinite(yaw) && std::abs(yaw) < 180.f && yaw != 0.f))
      throw ParameterError("BottleGrasp: alternative_yaws_deg holds " + grasp_detail::text(yaw) +
                           "; each must be finite, non-zero and within (-180, 180)");
  if (!(parameters.view_clearance >= 0.f && std::isfinite(parameters.view_clearance)))
    throw ParameterError("BottleGrasp: view_clearance (" +
                         grasp_detail::text(parameters.view_clearance) +
                         ") must be finite and >= 0");
}

namespace
{
/** The minor axis of the points' spread in the X-Y plane (the direction across which the slab is
 * narrowest for an oval or a flat body); +Y when the spread is the same in every direction. */
Eigen::Vector3f
minorHorizontalAxis(const std::vector<Eigen::Vector3f>& points)
{
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points)
    mean += p.head<2>().cast<double>();
  mean /= static_cast<double>(points.size());
  double sxx = 0.0, syy = 0.0, sxy = 0.0;
  for (const auto& p : points) {
    const Eigen::Vector2d d = p.head<2>().cast<double>() - mean;
    sxx += d.x() * d.x();
    syy += d.y() * d.y();
    sxy += d.x() * d.y();
  }
  const double major = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  return Eigen::Vector3f(static_cast<float>(-std::sin(major)), static_cast<float>(std::cos(major)),
                         0.f);
}
}  // namespace

Grasp
BottleGrasp::estimate(const GraspRequest& request)
{
  return estimateAt(request, {0.f}).front();
}

std::vector<Grasp>
BottleGrasp::candidates(const GraspRequest& request)
{
  std::vector<float> yaws_deg{0.f};
  yaws_deg.insert(yaws_deg.end(), parameters_.alternative_yaws_deg.begin(),
                  parameters_.alternative_yaws_deg.end());
  return estimateAt(request, yaws_deg);
}

std::vector<Grasp>
BottleGrasp::estimateAt(const GraspRequest& request, const std::vector<float>& yaws_deg)
{
  using namespace grasp_detail;
  const std::string estimator = name();
  const std::vector<Eigen::Vector3f>& points = finitePoints(request, estimator, kMinPoints);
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

  const bool body = parameters_.placement == Placement::body;
  const float half_slab =
      body ? std::max(parameters_.slab_half_height_fraction * height,
                      0.5f * request.gripper.finger_width)
           : parameters_.slab_half_height_fraction * height;
  std::vector<Eigen::Vector3f> slab;
  for (const auto& p : points)
    if (std::abs(p.z() - grasp.position.z()) <= half_slab)
      slab.push_back(p);
  if (slab.size() < 2)
    throw InputError(estimator + ": fewer than 2 points within " + text(half_slab) +
                     " of the grasp height " + text(grasp.position.z()));

  bool from_sensor = false;
  Eigen::Vector3f approach = Eigen::Vector3f::Zero();
  if (parameters_.use_sensor_origin && request.sensor_origin) {
    approach = horizontal(grasp.position - *request.sensor_origin);
    from_sensor = !approach.isZero();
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
    if (body) {
      // The whole body is seen: close across its narrowest side, from the reference's side.
      const Eigen::Vector3f across = minorHorizontalAxis(slab).cross(Eigen::Vector3f::UnitZ());
      approach = across.dot(approach) >= 0.f ? across : Eigen::Vector3f(-across);
    }
  }
  const Eigen::Vector3f start = grasp.position;
  std::vector<Grasp> grasps;
  for (const float yaw_deg : yaws_deg) {
    Grasp candidate = grasp;
    candidate.position = start;
    const float yaw = yaw_deg * static_cast<float>(M_PI / 180.0);
    candidate.frame = horizontalFrame(
        yaw_deg == 0.f ? approach
                       : Eigen::Vector3f(Eigen::AngleAxisf(yaw, Eigen::Vector3f::UnitZ()) * approach));
    if (yaw_deg != 0.f)
      candidate.warnings.push_back(estimator + ": approached " + text(yaw_deg) +
                                   " deg about the vertical from the first choice");
    const auto [lo, hi] = extentAlong(slab, candidate.closing());
    candidate.width = hi - lo;
    if (body) {
      const auto [near, far] = extentAlong(slab, candidate.approach());
      const float depth = std::min(std::max(0.5f * (far - near), 0.5f * candidate.width),
                                   parameters_.max_depth_fraction * request.gripper.finger_depth);
      candidate.position +=
          (0.5f * (lo + hi) - candidate.position.dot(candidate.closing())) * candidate.closing();
      candidate.position +=
          (near + depth - candidate.position.dot(candidate.approach())) * candidate.approach();
    }
    candidate.score = 1.f;
    checkOpening(candidate, request.gripper, "the object");
    if (!candidate.feasible)
      candidate.score = 0.f;
    else if (body && from_sensor)
      candidate.width =
          std::min(candidate.width + parameters_.view_clearance, request.gripper.max_opening);
    grasps.push_back(std::move(candidate));
  }
  return grasps;
}

}  // namespace pcl_grasp
