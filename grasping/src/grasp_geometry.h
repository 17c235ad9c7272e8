#pragma once

// Small geometric helpers the grasp estimators share (not installed).

#include <pcl_grasp/errors.h>
#include <pcl_grasp/grasping/grasp.h>
#include <pcl_grasp/grasping/grasp_estimator.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace pcl_grasp
{
namespace grasp_detail
{
/** The finite points of the request's cloud; InputError naming the estimator if there is no cloud
 * or fewer than min_points finite points. */
inline std::vector<Eigen::Vector3f>
finitePoints(const GraspRequest& request, const std::string& estimator, std::size_t min_points)
{
  if (!request.cloud)
    throw InputError(estimator + ": no input cloud");
  std::vector<Eigen::Vector3f> points;
  points.reserve(request.cloud->size());
  for (const auto& p : *request.cloud)
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
      points.emplace_back(p.x, p.y, p.z);
  if (points.size() < min_points)
    throw InputError(estimator + ": needs at least " + std::to_string(min_points) +
                     " finite points, got " + std::to_string(points.size()));
  return points;
}

/** Smallest and largest projection of the points on direction (+inf, -inf if there are none). */
inline std::pair<float, float>
extentAlong(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& direction)
{
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  for (const auto& p : points) {
    const float t = p.dot(direction);
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  return {lo, hi};
}

inline Eigen::Vector3f
mean(const std::vector<Eigen::Vector3f>& points)
{
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& p : points)
    sum += p.cast<double>();
  return (sum / static_cast<double>(std::max<std::size_t>(points.size(), 1))).cast<float>();
}

/** The horizontal part of v, normalised; zero if v is (nearly) vertical. */
inline Eigen::Vector3f
horizontal(const Eigen::Vector3f& v)
{
  const Eigen::Vector3f h(v.x(), v.y(), 0.f);
  return h.norm() > 1e-6f * std::max(1.f, v.norm()) ? Eigen::Vector3f(h.normalized())
                                                     : Eigen::Vector3f::Zero();
}

/** Frame of a horizontal approach: closing the horizontal perpendicular (Z x approach), so that
 * the third axis is +Z. */
inline Eigen::Matrix3f
horizontalFrame(const Eigen::Vector3f& approach)
{
  return Grasp::makeFrame(approach, Eigen::Vector3f::UnitZ().cross(approach));
}

/** The handle's bar at the handle's height: the mean of the handle points within half_height of
 * the handle centroid's z. The centroid of a loop lies inside the loop, in the air; the bar is
 * where the fingers can close. Falls back to the centroid if the slab holds fewer than 3 points. */
inline Eigen::Vector3f
handleBarPoint(const std::vector<Eigen::Vector3f>& handle_points, float half_height)
{
  const Eigen::Vector3f centroid = mean(handle_points);
  std::vector<Eigen::Vector3f> slab;
  for (const auto& p : handle_points)
    if (std::abs(p.z() - centroid.z()) <= half_height)
      slab.push_back(p);
  return slab.size() >= 3 ? mean(slab) : centroid;
}

inline std::string
text(double value)
{
  std::ostringstream stream;
  stream.precision(3);
  stream << value;
  return stream.str();
}

/** Flags the grasp infeasible if it is wider than the gripper opens. */
inline void
checkOpening(Grasp& grasp, const GripperModel& gripper, const std::string& what)
{
  if (grasp.width > gripper.max_opening) {
    grasp.feasible = false;
    grasp.warnings.push_back(grasp.strategy + ": " + what + " is " + text(grasp.width) +
                             " m wide, more than the gripper's max_opening of " +
                             text(gripper.max_opening) + " m");
  }
}

/** ParameterError "<class_name>: bar_half_height_fraction (<value>) must lie in (0, 10]". */
inline void
checkBarHalfHeightFraction(const std::string& class_name, float fraction)
{
  if (!(fraction > 0.f && fraction <= 10.f))
    throw ParameterError(class_name + ": bar_half_height_fraction (" + text(fraction) +
                         ") must lie in (0, 10]");
}

/** The finite points of the request's cloud (see finitePoints: at least Estimation::kMinPoints),
 * after running a handle estimation (a pcl::Histogram<1> feature) on the cloud into value; an
 * InputError the estimation throws comes out prefixed with the estimator's name. */
template <typename Estimation>
std::vector<Eigen::Vector3f>
runHandleEstimation(Estimation& estimation, const GraspRequest& request,
                    const std::string& estimator, pcl::PointCloud<pcl::Histogram<1>>& value)
{
  std::vector<Eigen::Vector3f> points = finitePoints(request, estimator, Estimation::kMinPoints);
  estimation.setInputCloud(request.cloud);
  try {
    estimation.compute(value);
  }
  catch (const InputError& error) {
    throw InputError(estimator + ": " + error.what());
  }
  return points;
}

/** The grasp of a handle's bar: at handleBarPoint of the request's points at handle_indices, in
 * the frame frame_at(position) returns (which may throw), as wide as the handle along the closing
 * axis, scored score if the gripper opens that wide and 0 otherwise. */
template <typename FrameAt>
Grasp
handleBarGrasp(const GraspRequest& request, const std::string& estimator,
               const pcl::Indices& handle_indices, float half_height, const FrameAt& frame_at,
               float score)
{
  std::vector<Eigen::Vector3f> handle;
  handle.reserve(handle_indices.size());
  for (const auto index : handle_indices)
    handle.push_back((*request.cloud)[index].getVector3fMap());

  Grasp grasp;
  grasp.strategy = estimator;
  grasp.object_class = request.object_class;
  grasp.position = handleBarPoint(handle, half_height);
  grasp.frame = frame_at(grasp.position);
  const auto [lo, hi] = extentAlong(handle, grasp.closing());
  grasp.width = hi - lo;
  grasp.score = score;
  checkOpening(grasp, request.gripper, "the handle");
  if (!grasp.feasible)
    grasp.score = 0.f;
  return grasp;
}

}  // namespace grasp_detail
}  // namespace pcl_grasp
