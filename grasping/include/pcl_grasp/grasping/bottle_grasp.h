#pragma once

#include <pcl_grasp/grasping/grasp_estimator.h>

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace pcl_grasp
{
/** The paper's Glass/Bottle strategy (section II.D), registry name "bottle_side": grasp the
 * object's body at the centroid's height, approached horizontally, the fingers closing
 * horizontally across it.
 *
 * Approach (horizontal, towards the object):
 * - from the sensor's side when the request has a sensor_origin and use_sensor_origin is set:
 *   the horizontal direction from the sensor towards the centroid, so the palm stays on the seen
 *   side of the object (and the closing direction crosses the line of sight, along which the
 *   view shows the body's whole width);
 * - else, with Placement::body, across the body's narrowest side: the closing direction is the
 *   minor axis of the slab's horizontal spread (an oval or flat bottle is closed on across its
 *   flat faces), the approach the side of it nearer the paper's reference direction;
 * - else (Placement::centroid) the paper's fixed reference point: from reference_point towards
 *   the centroid.
 * Closing: Z x approach, so the grasp's third axis is +Z. Width: the extent along closing of the
 * slab of points within the slab's half-height of the grasp height (the body's width there; a
 * one-sided view still spans it). Infeasible, with a warning, when that exceeds the gripper's
 * max_opening. score: 1, or 0 when infeasible.
 *
 * Gripping point (Placement::body, the default; departures from the paper, which grips at the
 * centroid of the points): at the centroid's height; across, the middle of the slab's extent
 * along closing (the fingers open symmetrically about it); along the approach, the body's middle
 * (half the slab's extent along the approach, or half its width when that is larger, as when only
 * the near side is seen: the centroid of a one-sided view lies in front of the axis), but never
 * more than max_depth_fraction * finger_depth behind the slab's near surface: the palm stands
 * behind the fingers' roots, and a body wider than the fingers are long is held off-centre
 * rather than pushed into the palm. The slab's half-height is at least half the finger width
 * (the fingers touch all of that). Placement::centroid is the paper's rule as written. */
class BottleGrasp : public GraspEstimator
{
public:
  using Ptr = std::shared_ptr<BottleGrasp>;
  using ConstPtr = std::shared_ptr<const BottleGrasp>;

  enum class Placement
  {
    centroid,  ///< the paper: at the centroid of the points
    body       ///< at the body's middle, within the fingers' reach (see the class comment)
  };

  enum class Height
  {
    centroid,   ///< the paper: the centroid's z
    mid_height  ///< halfway between the lowest and highest point
  };

  struct Parameters
  {
    /** Approach from the sensor's side when the request has a sensor origin. */
    bool use_sensor_origin = true;
    /** The paper's point "(60, 60) on the X-Y plane at the centroid height", read as millimetres
     * and given in metres. With reference_relative_to_centroid it is an offset from the
     * centroid, so the approach is always along -reference_point (for the default: 45 degrees
     * between the principal axis -X and -Y, whatever the object's size and position); otherwise
     * it is a point of the aligned frame, as in the paper, and must differ from the centroid. */
    Eigen::Vector2f reference_point = Eigen::Vector2f(0.06f, 0.06f);
    bool reference_relative_to_centroid = true;
    Height height = Height::centroid;
    /** Half-height of the slab measuring the width, as a fraction of the object's height, in
     * (0, 0.5]. 0.05: 12 mm on a 24 cm bottle, a few hundred points at 5000. */
    float slab_half_height_fraction = 0.05f;
    Placement placement = Placement::body;
    /** Placement::body: the deepest the gripping point lies behind the body's near surface, as a
     * fraction of the gripper's finger_depth, in (0, 1]. 0.6: 24 mm of 40 mm fingers, which
     * leaves the palm clear when the pads hold the object 10 mm from the fingertips, and keeps
     * the contact normals of an 85 mm round body within 26 degrees of the closing direction. */
    float max_depth_fraction = 0.6f;
    /** Placement::body, approached from the sensor (a single view): added to the width, up to
     * the gripper's max_opening, m, >= 0. The view does not show the body's far side, so the
     * width it measures is a lower bound (a glass widening just above the grasp, hidden from a
     * camera above the table); the handle strategies' bar_clearance does the same. */
    float view_clearance = 0.01f;
    /** candidates(): after the grasp estimate() gives, the same grasp with its approach turned by
     * these angles about the vertical (degrees, each finite, non-zero, within (-180, 180)), in
     * order, for a planner whose first choice meets a neighbour or the table. The default stays
     * within 60 degrees of the first choice: from the sensor's side, the body's width is seen. */
    std::vector<float> alternative_yaws_deg = {30.f, -30.f, 60.f, -60.f};
  };

  /** The paper's rule as written: Placement::centroid, the other fields at their defaults. */
  static Parameters
  paperParameters();

  /** Fewest finite points estimate() accepts. */
  static constexpr std::size_t kMinPoints = 10;

  /** Throws ParameterError naming the field out of range. */
  /** Default parameters (a separate constructor: a nested struct's member initialisers cannot
   * serve as a default argument inside its enclosing class). */
  BottleGrasp();
  explicit BottleGrasp(const Parameters& parameters);

  std::string
  name() const override
  {
    return "bottle_side";
  }

  /** InputError for fewer than kMinPoints finite points or an object without height. */
  Grasp
  estimate(const GraspRequest& request) override;

  /** estimate()'s grasp, then one per alternative_yaws_deg (the approach turned about the
   * vertical through the body, the width and the gripping point measured again along it); a
   * turned approach adds the warning "bottle_side: approached <a> deg about the vertical from the
   * first choice". */
  std::vector<Grasp>
  candidates(const GraspRequest& request) override;

  const Parameters&
  getParameters() const
  {
    return parameters_;
  }

private:
  std::vector<Grasp>
  estimateAt(const GraspRequest& request, const std::vector<float>& yaws_deg);

  Parameters parameters_;
};

}  // namespace pcl_grasp
