#pragma once

#include <pcl_grasp/grasping/grasp_estimator.h>

#include <Eigen/Core>

#include <memory>
#include <string>

namespace pcl_grasp
{
/** The paper's Glass/Bottle strategy (section II.D), registry name "bottle_side": grasp the
 * object at its centroid (the mean of the points), approached horizontally, the fingers closing
 * horizontally across it.
 *
 * Approach (horizontal, towards the object's centroid):
 * - from the sensor's side when the request has a sensor_origin and use_sensor_origin is set:
 *   the horizontal direction from the sensor towards the centroid, so the palm stays on the seen
 *   side of the object;
 * - else the paper's fixed reference point: from reference_point towards the centroid.
 * Closing: Z x approach, so the grasp's third axis is +Z. Width: the extent along closing of the
 * points within slab_half_height_fraction * object height of the grasp height (the object's
 * diameter there; a one-sided view still spans it). Infeasible, with a warning, when that exceeds
 * the gripper's max_opening. score: 1, or 0 when infeasible. */
class BottleGrasp : public GraspEstimator
{
public:
  using Ptr = std::shared_ptr<BottleGrasp>;
  using ConstPtr = std::shared_ptr<const BottleGrasp>;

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
  };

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

  const Parameters&
  getParameters() const
  {
    return parameters_;
  }

private:
  Parameters parameters_;
};

}  // namespace pcl_grasp
