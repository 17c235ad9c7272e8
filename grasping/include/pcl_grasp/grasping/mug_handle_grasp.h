#pragma once

#include <pcl_grasp/features/cylinder_handle_estimation.h>
#include <pcl_grasp/grasping/grasp_estimator.h>

#include <memory>
#include <string>

namespace pcl_grasp
{
/** The paper's Mug/Pitcher strategy (section II.D, the second, cylinder-fit one), registry name
 * "mug_handle": CylinderHandleEstimation on the aligned cloud finds the body's cylinder and the
 * handle points (those outside its shell).
 *
 * - Gripping point (departure from the paper, whose mean of the handle points lies inside the
 *   loop, in the air: about 7 mm from the generated mug's tube): the handle's bar, the handle
 *   points within twice bar_half_height_fraction * radius (at least half the finger width) of the
 *   handle's outermost point away from the axis, where fingers coming from outside meet the
 *   handle first with nothing beyond it (for a D-shaped loop its outer bar at mid-height, for an
 *   ear fixed at the rim its apex); the point is their mean, put in the middle of the bar's
 *   thickness across.
 * - Approach: horizontal, from the gripping point towards the cylinder's axis.
 * - Closing: horizontal, perpendicular to the approach (Z x approach): a vertical handle's loop
 *   lies in the vertical plane containing the approach, so the fingers close across its bar.
 * - width: the bar's thickness: the larger of the extent along the closing direction of the
 *   handle points within half the finger width of the gripping point's height and the bar's
 *   extent along the approach (a bar is about as thick across as it is deep, and a view from the
 *   side shows only its face towards the camera; the part not seen is taken to lie away from the
 *   sensor).
 * score: the feature's value 1 - exp(-c ratio). No handle (fewer than max(min_handle_points,
 * min_handle_fraction * points) handle points, or a bar thicker than max_bar_fraction of the
 * cylinder's diameter: a bulge of the body, not a handle) is an InputError "mug_handle: no handle
 * found (...)"; width > max_opening is infeasible. */
class MugHandleGrasp : public GraspEstimator
{
public:
  using Ptr = std::shared_ptr<MugHandleGrasp>;
  using ConstPtr = std::shared_ptr<const MugHandleGrasp>;
  using Estimation = CylinderHandleEstimation<pcl::PointXYZ>;

  struct Parameters
  {
    Estimation::Parameters cylinder;
    /** Fewest handle points for a handle, >= 1. */
    int min_handle_points = 10;
    /** Fewest handle points as a fraction of the finite points, in [0, 1]. 0.01: the generated
     * mug's handle holds about 5%, stray points on a glass far less. */
    float min_handle_fraction = 0.01f;
    /** Half-height of the slab that finds the bar, as a fraction of the cylinder's radius, in
     * (0, 10]. 0.1: 4 mm on a 4 cm mug, within the tube's 6 mm radius. */
    float bar_half_height_fraction = 0.1f;
    /** The thickest bar taken for a handle, as a fraction of the cylinder's diameter, in (0, 1].
     * 1/3: a mug's handle is a few times thinner than its body (the generated mug: 12 mm on
     * 80 mm). */
    float max_bar_fraction = 1.f / 3.f;
    /** Added to the bar's thickness for the opening, m, >= 0: a single view shows one side of
     * the bar, so its thickness and middle are known to a few millimetres, and beside a handle
     * there is room to open wider. */
    float bar_clearance = 0.01f;
  };

  /** Throws ParameterError naming the field out of range. */
  /** Default parameters (a separate constructor: a nested struct's member initialisers cannot
   * serve as a default argument inside its enclosing class). */
  MugHandleGrasp();
  explicit MugHandleGrasp(const Parameters& parameters);

  std::string
  name() const override
  {
    return "mug_handle";
  }

  Grasp
  estimate(const GraspRequest& request) override;

  const Parameters&
  getParameters() const
  {
    return parameters_;
  }
  /** The feature with its side results (cylinder, handle indices) of the last estimate(). */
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
