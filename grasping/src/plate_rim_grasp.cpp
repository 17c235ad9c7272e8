#include <pcl_grasp/grasping/plate_rim_grasp.h>

#include "grasp_geometry.h"

#include <Eigen/Eigenvalues>

namespace pcl_grasp
{
PlateRimGrasp::PlateRimGrasp() : PlateRimGrasp(Parameters{}) {}

PlateRimGrasp::PlateRimGrasp(const Parameters& parameters) : parameters_(parameters)
{
  using grasp_detail::text;
  if (parameters.buckets < 2 || parameters.buckets > 1000)
    throw ParameterError("PlateRimGrasp: buckets (" + std::to_string(parameters.buckets) +
                         ") must lie in [2, 1000]");
  if (!(std::isfinite(parameters.neighbourhood_radius) && parameters.neighbourhood_radius > 0.f))
    throw ParameterError("PlateRimGrasp: neighbourhood_radius (" +
                         text(parameters.neighbourhood_radius) + ") must be finite and > 0");
  if (!(std::isfinite(parameters.clearance) && parameters.clearance >= 0.f))
    throw ParameterError("PlateRimGrasp: clearance (" + text(parameters.clearance) +
                         ") must be finite and >= 0");
  if (!(std::isfinite(parameters.view_clearance) && parameters.view_clearance >= 0.f))
    throw ParameterError("PlateRimGrasp: view_clearance (" + text(parameters.view_clearance) +
                         ") must be finite and >= 0");
}

Grasp
PlateRimGrasp::estimate(const GraspRequest& request)
{
  using namespace grasp_detail;
  bucket_maxima_.clear();
  const std::vector<Eigen::Vector3f>& points = finitePoints(request, name(), kMinPoints);
  // Across the body: the extent along the aligned frame's minor horizontal axis, Y.
  const auto [y_min, y_max] = extentAlong(points, Eigen::Vector3f::UnitY());
  Eigen::Vector3f towards_camera = Eigen::Vector3f::Zero();
  if (parameters_.use_sensor_origin && request.sensor_origin)
    towards_camera = Eigen::Vector3f(request.sensor_origin->x(), request.sensor_origin->y(), 0.f);
  if (towards_camera.norm() < 1e-6f)
    return estimateAtPlusX(points, request, y_max - y_min);
  // The rule grips the rim at its largest x: turn the object so that +X faces the camera.
  const float yaw = std::atan2(towards_camera.y(), towards_camera.x());
  const Eigen::Matrix3f to_facing = Eigen::AngleAxisf(-yaw, Eigen::Vector3f::UnitZ()).matrix();
  facing_points_.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    facing_points_[i] = to_facing * points[i];
  const Eigen::Affine3f back(Eigen::AngleAxisf(yaw, Eigen::Vector3f::UnitZ()));
  Grasp grasp = estimateAtPlusX(facing_points_, request, y_max - y_min);
  if (grasp.feasible)
    grasp.width = std::min(grasp.width + parameters_.view_clearance, request.gripper.max_opening);
  for (auto& maximum : bucket_maxima_)
    maximum = back * maximum;
  return grasp.transformed(back);
}

Grasp
PlateRimGrasp::estimateAtPlusX(const std::vector<Eigen::Vector3f>& points,
                               const GraspRequest& request, float across_body)
{
  using namespace grasp_detail;
  const std::string estimator = name();
  const auto [z_min, z_max] = extentAlong(points, Eigen::Vector3f::UnitZ());
  const auto [x_min, x_max] = extentAlong(points, Eigen::Vector3f::UnitX());
  const auto [y_min, y_max] = extentAlong(points, Eigen::Vector3f::UnitY());

  Grasp grasp;
  grasp.strategy = estimator;
  grasp.object_class = request.object_class;

  // The paper's buckets: the point of maximum x in each slab of z.
  const int buckets = parameters_.buckets;
  const float height = z_max - z_min;
  std::vector<int> best(buckets, -1);
  int overall = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3f& p = points[i];
    const int b = height > 0.f
                      ? std::min(buckets - 1, static_cast<int>((p.z() - z_min) / height * buckets))
                      : 0;
    if (best[b] < 0 || p.x() > points[best[b]].x())
      best[b] = static_cast<int>(i);
    if (p.x() > points[overall].x())
      overall = static_cast<int>(i);
  }
  int largest = -1, smallest = -1;
  for (const int index : best) {
    if (index < 0)
      continue;
    bucket_maxima_.push_back(points[index]);
    if (largest < 0 || points[index].x() > points[largest].x())
      largest = index;
    if (smallest < 0 || points[index].x() < points[smallest].x())
      smallest = index;
  }
  std::vector<std::string> bucket_warnings;
  Eigen::Vector3f approach = points[smallest] - points[largest];
  approach.y() = 0.f;
  if (!(approach.norm() > 1e-6f * std::max(1.f, x_max - x_min))) {
    bucket_warnings.push_back(estimator + ": every bucket reaches as far out; approached along -X");
    approach = -Eigen::Vector3f::UnitX();
  }
  else if (approach.z() > 0.f) {
    bucket_warnings.push_back(estimator +
                              ": the widest slab is at the bottom, which the rule would approach "
                              "from below; approached horizontally instead");
    approach.z() = 0.f;
  }
  if (approach.norm() < 1e-6f)
    approach = -Eigen::Vector3f::UnitX();
  approach.normalize();

  Eigen::Vector3f rim_point = points[overall];
  std::vector<Eigen::Vector3f> near;
  if (parameters_.approach == Approach::along_wall) {
    // The rim is the top edge: the outermost of the points near the top (a bowl that bulges
    // below its lip would otherwise be held at the bulge, with the lip above the palm).
    const float top = z_max - 0.5f * parameters_.neighbourhood_radius;
    for (const auto& p : points)
      if (p.z() >= top && (rim_point.z() < top || p.x() > rim_point.x()))
        rim_point = p;
    // What the fingers hold: the rim within half their width of the gripping point along Y.
    const float half_width = 0.5f * request.gripper.finger_width;
    for (const auto& p : points)
      if ((p - rim_point).norm() <= parameters_.neighbourhood_radius &&
          std::abs(p.y() - rim_point.y()) <= half_width)
        near.push_back(p);
  }
  else
    for (const auto& p : points)
      if ((p - rim_point).norm() <= parameters_.neighbourhood_radius)
        near.push_back(p);
  Eigen::Vector3f thin = Eigen::Vector3f::UnitZ();
  if (parameters_.approach == Approach::along_wall && near.size() >= 3) {
    // The wall's profile in the X-Z plane: its major axis runs along the wall, its minor across.
    const Eigen::Vector3f centre = mean(near);
    double sxx = 0.0, szz = 0.0, sxz = 0.0;
    for (const auto& p : near) {
      const double dx = p.x() - centre.x(), dz = p.z() - centre.z();
      sxx += dx * dx;
      szz += dz * dz;
      sxz += dx * dz;
    }
    const double angle = 0.5 * std::atan2(2.0 * sxz, sxx - szz);
    Eigen::Vector3f wall(static_cast<float>(std::cos(angle)), 0.f,
                         static_cast<float>(std::sin(angle)));
    if (wall.dot(mean(points) - rim_point) < 0.f)
      wall = -wall;
    if (wall.z() > 0.f) {
      grasp.warnings.push_back(estimator +
                               ": the wall at the rim rises towards the object, which would be "
                               "approached from below; approached horizontally instead");
      wall.z() = 0.f;
    }
    if (wall.norm() > 1e-6f) {
      approach = wall.normalized();
      thin = Eigen::Vector3f::UnitY().cross(approach);
      bucket_warnings.clear();
    }
  }
  else if (near.size() >= 3) {
    // The rim around the gripping point: its least-variance axis is the thin one.
    const Eigen::Vector3f centre = mean(near);
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (const auto& p : near) {
      const Eigen::Vector3d d = (p - centre).cast<double>();
      covariance += d * d.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
    thin = solver.eigenvectors().col(0).cast<float>();
  }
  grasp.warnings.insert(grasp.warnings.end(), bucket_warnings.begin(), bucket_warnings.end());
  if (std::abs(thin.dot(approach)) > 0.999f) {
    // A rim whose thin axis is the approach cannot be closed across; close vertically.
    grasp.warnings.push_back(estimator + ": the rim is thin along the approach");
    thin = Eigen::Vector3f::UnitZ();
  }
  grasp.frame = Grasp::makeFrame(approach, thin);

  const auto [lo, hi] = extentAlong(near, thin);
  const float thickness = near.empty() ? 0.f : hi - lo;
  grasp.position = rim_point + (0.5f * (lo + hi) - rim_point.dot(thin)) * thin;
  const float cosine = std::max(0.2f, std::abs(grasp.closing().dot(thin)));
  grasp.width = thickness / cosine + parameters_.clearance;

  grasp.score = 1.f;
  if (height > std::max(x_max - x_min, y_max - y_min)) {
    grasp.warnings.push_back(estimator +
                             ": the object is taller than wide, unlike a plate or bowl");
    grasp.score = 0.5f;
  }
  checkOpening(grasp, request.gripper, "the rim");
  if (parameters_.hold_small_whole && across_body <= request.gripper.max_opening) {
    grasp.feasible = false;
    grasp.warnings.push_back(estimator + ": the object is " + text(across_body) +
                             " m across, within the gripper's max_opening of " +
                             text(request.gripper.max_opening) + " m: held across its body");
  }
  if (!grasp.feasible)
    grasp.score = 0.f;
  return grasp;
}

}  // namespace pcl_grasp
