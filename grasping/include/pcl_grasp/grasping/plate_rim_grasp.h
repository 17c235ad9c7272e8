#pragma once

#include <pcl_grasp/grasping/grasp_estimator.h>

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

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
 * is across the rim. With Approach::along_wall (the default) the gripping point and the approach
 * also depart from the rule: the gripping point is the outermost (largest x) of the points within
 * neighbourhood_radius / 2 of the top, the rim's top edge (a bowl that bulges below its lip is
 * otherwise held at the bulge, the lip above the palm); the rim is the points within
 * neighbourhood_radius of the gripping point and within half the finger width of it along Y (what
 * the fingers hold); their spread in the X-Z plane gives the wall's direction at the rim (major
 * axis) and its thin direction (minor axis). The approach runs along the wall, towards the object's
 * centroid (down a bowl's wall, in along a flat plate's rim), and the fingers close across the
 * wall, so that the pads meet its faces squarely: the bucket rule's line from the rim to the lowest
 * slab's maximum follows the chord of a curved wall, not the wall at the rim, and a closing made
 * orthogonal to it meets the faces at the chord's angle. With Approach::buckets (the paper's rule)
 * the closing is the thin direction of all the points within neighbourhood_radius (their
 * least-variance axis) made orthogonal to the approach. width = the rim thickness (the extent along
 * the thin direction) / |cos| of the angle between the closing and the thin direction (the span the
 * tilted fingers close over), + clearance. An approach that would come from below the object is
 * made horizontal (warning); a flat object (all maxima equal) is approached horizontally along -X
 * (buckets). Infeasible when width > max_opening, and, with hold_small_whole, when the whole object
 * is narrower across (its extent along Y, the minor horizontal axis of the aligned frame) than the
 * gripper opens: a dish that small is held across its body (the planner's next strategy,
 * bottle_side in the default plan), its wall being too short and too curved under the fingers' pads
 * for a rim pinch. score: 1, halved when the object is taller than wide (the paper's assumption
 * fails), 0 when infeasible. */
class PlateRimGrasp : public GraspEstimator
{
public:
  using Ptr = std::shared_ptr<PlateRimGrasp>;
  using ConstPtr = std::shared_ptr<const PlateRimGrasp>;

  enum class Approach
  {
    buckets,    ///< the paper: from the largest bucket maximum towards the smallest
    along_wall  ///< along the wall at the rim, closing across it (see the class comment)
  };

  struct Parameters
  {
    Approach approach = Approach::along_wall;
    /** Slabs along Z, in [2, 1000]; the paper: 6. */
    int buckets = 6;
    /** Radius of the neighbourhood that measures the rim, m, > 0. Must exceed the rim's
     * thickness; 0.015 is 4 times a plate's (the least-variance axis is then clearly the thin
     * one) and within a finger's width of the edge. */
    float neighbourhood_radius = 0.015f;
    /** Added to the measured opening, m, >= 0; 0 reports the rim's own span like the other
     * strategies report the object's. */
    float clearance = 0.f;
    /** Flag an object the gripper can hold across its body infeasible (see the class comment). */
    bool hold_small_whole = true;
    /** With a sensor origin in the request, grip the rim on the camera's side (the rule's +X is
     * then the horizontal direction from the object's axis towards the camera): the side the view
     * shows from outside. */
    bool use_sensor_origin = true;
    /** With a sensor origin (a single view), added to the opening, m, >= 0: the view shows one
     * face of the rim (the outer one on the camera's side), not its thickness. 10 mm, as the
     * handle bars and bottle_side get. */
    float view_clearance = 0.01f;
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

  /** The rule's bucket maxima of the last estimate(): the point of maximum x of each non-empty
   * slab, from the lowest slab up (empty before the first estimate and after one that found too few
   * points). For drawing and debugging. */
  const std::vector<Eigen::Vector3f>&
  getBucketMaxima() const
  {
    return bucket_maxima_;
  }

private:
  /** The rule as written, at the rim of largest x; across_body is the object's extent across
   * (hold_small_whole). */
  Grasp
  estimateAtPlusX(const std::vector<Eigen::Vector3f>& points, const GraspRequest& request,
                  float across_body);

  Parameters parameters_;
  std::vector<Eigen::Vector3f> bucket_maxima_;
  /** The points turned to face the camera, kept between calls for its memory. */
  std::vector<Eigen::Vector3f> facing_points_;
};

}  // namespace pcl_grasp
