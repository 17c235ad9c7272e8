#pragma once

// Small geometric helpers the grasp estimators share (not installed).

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/core/thread_buffer.h>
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
 * or fewer than min_points finite points. The points are the calling thread's buffer, kept for
 * the next call (allocating it afresh each time faulted its pages in afresh): valid until then. */
inline const std::vector<Eigen::Vector3f>&
finitePoints(const GraspRequest& request, const std::string& estimator, std::size_t min_points)
{
  if (!request.cloud)
    throw InputError(estimator + ": no input cloud");
  auto& points = threadBuffer<std::vector<Eigen::Vector3f>, struct FinitePoints>();
  // Every point written, counted if finite: no branch to mispredict.
  points.resize(request.cloud->size());
  std::size_t count = 0;
  for (const auto& p : *request.cloud) {
    points[count] = Eigen::Vector3f(p.x, p.y, p.z);
    const bool finite = std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
    count += static_cast<std::size_t>(finite);
  }
  points.resize(count);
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

/** The points within half_height of height. */
inline std::vector<Eigen::Vector3f>
slabAt(const std::vector<Eigen::Vector3f>& points, float height, float half_height)
{
  std::vector<Eigen::Vector3f> slab;
  for (const auto& p : points)
    if (std::abs(p.z() - height) <= half_height)
      slab.push_back(p);
  return slab;
}

/** The handle's bar: the handle points within depth of the handle's outermost point along
 * outward (robust: its 95th percentile), the part of the loop that fingers coming in along
 * -outward meet first with nothing beyond it. The centroid of a loop lies inside the loop, in the
 * air, and its height is pulled towards whichever arm the view shows more of; a handle that
 * slants (an ear fixed at the rim) has its bar at the apex, not at mid-height. Every handle point
 * if fewer than 3 are that far out. */
inline std::vector<Eigen::Vector3f>
handleBar(const std::vector<Eigen::Vector3f>& handle_points, const Eigen::Vector3f& outward,
          float depth)
{
  std::vector<float> reach;
  reach.reserve(handle_points.size());
  for (const auto& p : handle_points)
    reach.push_back(p.dot(outward));
  if (reach.empty())
    return handle_points;
  const std::size_t top = reach.size() - 1 - reach.size() / 20;
  std::nth_element(reach.begin(), reach.begin() + top, reach.end());
  const float apex = reach[top];
  std::vector<Eigen::Vector3f> bar;
  for (const auto& p : handle_points)
    if (p.dot(outward) >= apex - depth)
      bar.push_back(p);
  return bar.size() >= 3 ? bar : handle_points;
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

/** ParameterError "<class_name>: max_bar_fraction (<value>) must lie in (0, 1]". */
inline void
checkMaxBarFraction(const std::string& class_name, float fraction)
{
  if (!(fraction > 0.f && fraction <= 1.f))
    throw ParameterError(class_name + ": max_bar_fraction (" + text(fraction) +
                         ") must lie in (0, 1]");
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

/** What a handle's bar may be: at most max_thickness thick (else it is a bulge of the body, not a
 * handle: an InputError "<estimator>: no handle found (...)" naming what, e.g. "the cylinder's
 * diameter"), and how much wider than its thickness the fingers open (the side of the bar the
 * view does not show). Metres. */
struct BarLimits
{
  float max_thickness;
  std::string what;
  float clearance;
};

/** The grasp of a handle's bar, the handle points being the request's points at handle_indices:
 * at the mean of handleBar (with outward the reverse of the approach frame_at gives at the handle
 * points' mean, and depth 2 * half_height, at least half the finger width), in the frame
 * frame_at(position) returns (which may throw), scored score if the gripper opens wide enough and
 * 0 otherwise.
 *
 * width: the bar's thickness, the larger of its extent along the closing direction (of the handle
 * points the fingers touch: within half the finger width of the gripping point's height) and its
 * extent along the approach: a bar is about as thick across as it is deep, and a view from the
 * side shows only the one face of it that faces the camera. The gripping point is put in the
 * middle of that thickness across; when the view shows less than the thickness across, the
 * hidden part is taken to lie away from the sensor. The width is the thickness plus
 * limits.clearance; a bar thicker than limits.max_thickness is an InputError. */
template <typename FrameAt>
Grasp
handleBarGrasp(const GraspRequest& request, const std::string& estimator,
               const pcl::Indices& handle_indices, float half_height, const FrameAt& frame_at,
               float score, const BarLimits& limits)
{
  std::vector<Eigen::Vector3f> handle;
  handle.reserve(handle_indices.size());
  for (const auto index : handle_indices)
    handle.push_back((*request.cloud)[index].getVector3fMap());

  Grasp grasp;
  grasp.strategy = estimator;
  grasp.object_class = request.object_class;
  const Eigen::Vector3f outward = -frame_at(mean(handle)).col(0);
  const float finger_half_width = 0.5f * request.gripper.finger_width;
  const std::vector<Eigen::Vector3f> bar =
      handleBar(handle, outward, std::max(2.f * half_height, finger_half_width));
  grasp.position = mean(bar);
  grasp.frame = frame_at(grasp.position);

  std::vector<Eigen::Vector3f> held =
      slabAt(handle, grasp.position.z(), std::max(half_height, finger_half_width));
  if (held.size() < 3)
    held = bar;
  const auto [lo, hi] = extentAlong(held, grasp.closing());
  const auto [near, far] = extentAlong(bar, grasp.approach());
  const float across = hi - lo;
  const float thickness = std::max(across, far - near);
  float centre = 0.5f * (lo + hi);
  if (request.sensor_origin && thickness > across) {
    const float away = grasp.closing().dot(grasp.position - *request.sensor_origin);
    centre += (away >= 0.f ? 0.5f : -0.5f) * (thickness - across);
  }
  if (thickness > limits.max_thickness)
    throw InputError(estimator + ": no handle found (the bar would be " + text(thickness) +
                     " m thick, more than " + limits.what + " allows, " +
                     text(limits.max_thickness) + " m: a bulge of the body, not a handle)");
  grasp.position += (centre - grasp.position.dot(grasp.closing())) * grasp.closing();
  grasp.width = thickness + limits.clearance;
  grasp.score = score;
  checkOpening(grasp, request.gripper, "the handle");
  if (!grasp.feasible)
    grasp.score = 0.f;
  return grasp;
}

}  // namespace grasp_detail
}  // namespace pcl_grasp
