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
 * - Gripping point: the paper's mean of the handle points gives the handle's height; the point
 *   itself is the mean of the handle points within bar_half_height_fraction * radius of that
 *   height. Departure from the paper: the mean of a loop lies inside it, in the air (about 7 mm
 *   from the generated mug's tube), while the slab's mean is on the handle's bar, where the
 *   fingers close.
 * - Approach: horizontal, from the gripping point towards the cylinder's axis.
 * - Closing: horizontal, perpendicular to the approach (Z x approach): a vertical handle's loop
 *   lies in the vertical plane containing the approach, so the fingers close across its bar.
 * - width: the extent of all handle points along the closing direction (the bar's thickness).
 * score: the feature's value 1 - exp(-c ratio). No handle (fewer than max(min_handle_points,
 * min_handle_fraction * points) handle points) is an InputError "mug_handle: no handle found
 * (...)"; width > max_opening is infeasible. */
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
