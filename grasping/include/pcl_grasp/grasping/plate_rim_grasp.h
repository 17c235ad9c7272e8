#pragma once

#include <pcl_grasp/grasping/grasp_estimator.h>

#include <memory>
#include <string>

namespace pcl_grasp
{
/** The paper's Plate/Bowl strategy (section II.D), registry name "plate_rim": grasp the rim.
 *
 * The paper's rule, in the aligned frame (Z up is the minor axis for a plate or bowl):
 * 1. the points are split into `buckets` (6) slabs evenly spaced in z between the lowest and the
 *    highest point; in each non-empty bucket the point of maximum x is found;
 * 2. the approach runs from the largest of these maxima towards the smallest (outside the rim,
 *    down and in along the wall's slope), taken in the X-Z plane (the rule compares x only, so the
 *    y of the maxima, sampling noise on a round rim, is dropped);
 * 3. the gripping point is the point of maximum x of the whole object.
 * Departures: the gripping point is moved along the rim's thin direction to the middle of the rim
 * (the paper's point lies on its surface), and the closing direction, which the paper leaves open,
 * is across the rim: the rim's thin direction (the least-variance axis of the points within
 * neighbourhood_radius of the gripping point) made orthogonal to the approach. width = the rim
 * thickness (the extent along the thin direction) / |cos| of the angle between the closing and
 * the thin direction (the span the tilted fingers close over), + clearance. An approach that
 * would come from below the object is made horizontal (warning); a flat object (all maxima equal)
 * is approached horizontally along -X. Infeasible when width > max_opening. score: 1, halved
 * when the object is taller than wide (the paper's assumption fails), 0 when infeasible. */
class PlateRimGrasp : public GraspEstimator
{
public:
  using Ptr = std::shared_ptr<PlateRimGrasp>;
  using ConstPtr = std::shared_ptr<const PlateRimGrasp>;

  struct Parameters
  {
    /** Slabs along Z, in [2, 1000]; the paper: 6. */
    int buckets = 6;
    /** Radius of the neighbourhood that measures the rim, m, > 0. Must exceed the rim's
     * thickness; 0.015 is 4 times a plate's (the least-variance axis is then clearly the thin
     * one) and within a finger's width of the edge. */
    float neighbourhood_radius = 0.015f;
    /** Added to the measured opening, m, >= 0; 0 reports the rim's own span like the other
     * strategies report the object's. */
    float clearance = 0.f;
  };

  /** Fewest finite points estimate() accepts. */
  static constexpr std::size_t kMinPoints = 10;

  /** Throws ParameterError naming the field out of range. */
  /** Default parameters (a separate constructor: a nested struct's member initialisers cannot
   * serve as a default argument inside its enclosing class). */
  PlateRimGrasp();
  explicit PlateRimGrasp(const Parameters& parameters);

  std::string
  name() const override
  {
    return "plate_rim";
  }

  /** InputError for fewer than kMinPoints finite points. */
  Grasp
  estimate(const GraspRequest& request) override;

  const Parameters&
  getParameters() const
  {
    return parameters_;
  }

private:
  Parameters parameters_;
};

}  // namespace pcl_grasp
