#pragma once

#include <pcl_grasp/features/hough_handle_estimation.h>
#include <pcl_grasp/grasping/grasp_estimator.h>

#include <memory>
#include <string>

namespace pcl_grasp
{
/** The paper's first Mug/Pitcher strategy (section II.D, Hough transform), registry name
 * "hough_handle": HoughHandleEstimation on the aligned cloud finds the body's boundary lines in
 * the X-Z and Y-Z projections and the handle points outside them.
 *
 * - Gripping point: as in MugHandleGrasp, the paper's mean of the points outside the boundary
 *   sets the height, and the mean of the handle points within bar_half_height_fraction * (the
 *   object's horizontal half-extent) of it is the point on the bar.
 * - Approach: the paper's perpendicular to the handle-side boundary line, from the handle towards
 *   the body (getApproachDirection(); for a handle seen in both projections the ratio-weighted
 *   combination of both perpendiculars).
 * - Closing: horizontal, perpendicular to the approach (Z x approach); the vertical if the
 *   approach is vertical.
 * - width: the bar's thickness (see MugHandleGrasp).
 * score: the feature's value. No asymmetric projection, fewer than min_handle_points handle
 * points, or a bar thicker than max_bar_fraction of the object's horizontal extent (a bulge of
 * the body seen beside the boundary lines, not a handle: typical when the handle is hidden behind
 * the body) is an InputError "hough_handle: no handle found (...)"; width > max_opening is
 * infeasible. */
class HoughHandleGrasp : public GraspEstimator
{
public:
  using Ptr = std::shared_ptr<HoughHandleGrasp>;
  using ConstPtr = std::shared_ptr<const HoughHandleGrasp>;
  using Estimation = HoughHandleEstimation<pcl::PointXYZ>;

  struct Parameters
  {
    Estimation::Parameters hough;
    /** Fewest handle points for a handle, >= 1. */
    int min_handle_points = 10;
    /** Half-height of the slab that finds the bar, as a fraction of the object's horizontal
     * half-extent (the larger of its x and y half-extents), in (0, 10]. */
    float bar_half_height_fraction = 0.1f;
    /** The thickest bar taken for a handle, as a fraction of the object's horizontal extent (twice
     * its larger half-extent), in (0, 1]. 1/3: a mug's handle is a few times thinner than its
     * body (the generated mug: 12 mm on 80 mm). */
    float max_bar_fraction = 1.f / 3.f;
    /** Added to the bar's thickness for the opening, m, >= 0: a single view shows one side of
     * the bar, so its thickness and middle are known to a few millimetres, and beside a handle
     * there is room to open wider. */
    float bar_clearance = 0.01f;
  };

  /** Throws ParameterError naming the field out of range. */
  /** Default parameters (a separate constructor: a nested struct's member initialisers cannot
   * serve as a default argument inside its enclosing class). */
  HoughHandleGrasp();
  explicit HoughHandleGrasp(const Parameters& parameters);

  std::string
  name() const override
  {
    return "hough_handle";
  }

  Grasp
  estimate(const GraspRequest& request) override;

  const Parameters&
  getParameters() const
  {
    return parameters_;
  }
  /** The feature with its side results of the last estimate(). */
  const Estimation&
  getEstimation() const
  {
    return estimation_;
  }

private:
  Parameters parameters_;
  Estimation estimation_;
};

}  // namespace pcl_grasp
