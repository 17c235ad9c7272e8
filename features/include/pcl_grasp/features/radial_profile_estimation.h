#pragma once

#include <pcl_grasp/features/global_shape_feature.h>

#include <pcl/point_types.h>

#include <Eigen/Core>

#include <cstddef>
#include <memory>
#include <vector>

namespace pcl_grasp
{
/** How round an upright object is about a vertical axis, and how its radius changes with height:
 * the "turned profile" that bottles, plates, bowls and mugs share and boxes, fruit, tools and toys
 * do not.
 *
 * Input: the object upright (+Z up, as UprightAlignment gives it). The points' (x, y) are fitted
 * with one circle (Kasa's algebraic least-squares fit, which is exact for points on any arc of a
 * circle, so a partial view of a cylinder gives its true axis). Then the height range (the
 * trim_fraction and 1 - trim_fraction quantiles of z) is cut into kSlices equal slices; for each,
 * the median distance of its points from the axis, and their spread about it.
 *
 * histogram[0]: circle radius / half the larger horizontal extent (the trimmed x and y ranges);
 *   about 1 for round objects seen from any side, large for flat faces (a box side fits a huge
 *   circle), clamped to max_ratio.
 * histogram[1 .. kSlices]: each slice's median distance from the axis / the circle radius, from
 *   the lowest slice up (a bottle's shoulder and neck, a bowl's widening, a ball's bulge),
 *   clamped to max_ratio; 0 for a slice with fewer than min_slice_points points.
 * histogram[kSlices + 1 .. 2 kSlices]: each slice's mean absolute deviation of the distance from
 *   its median / the circle radius (0 for a surface of revolution, larger for non-round sections
 *   or a handle sticking out), clamped to max_ratio; 0 for a sparse slice.
 *
 * All values are scale-free. Collinear points in (x, y) (no circle) give a radius ratio of
 * max_ratio and slice values 0. Throws InputError for fewer than kMinPoints finite points or no
 * height (every point at one z).
 *
 * \code
 * pcl_grasp::RadialProfileEstimation<pcl::PointXYZ> profile;
 * profile.setInputCloud(upright_cloud);
 * pcl::PointCloud<pcl::Histogram<9>> values;
 * profile.compute(values);
 * \endcode */
template <typename PointInT>
class RadialProfileEstimation : public GlobalShapeFeature<PointInT, pcl::Histogram<9>>
{
public:
  using Ptr = std::shared_ptr<RadialProfileEstimation<PointInT>>;
  using ConstPtr = std::shared_ptr<const RadialProfileEstimation<PointInT>>;
  using PointCloudOut = typename GlobalShapeFeature<PointInT, pcl::Histogram<9>>::PointCloudOut;

  static constexpr std::size_t kSlices = 4;
  static constexpr std::size_t kSize = 1 + 2 * kSlices;
  static constexpr std::size_t kMinPoints = 10;

  struct Parameters
  {
    /** Fraction of the points left out at each end of z, x and y when measuring the height and
     * the extents; in [0, 0.25). */
    double trim_fraction = 0.01;
    /** A slice with fewer points gives 0 for its radius and spread; >= 1. */
    std::size_t min_slice_points = 5;
    /** Upper bound of every ratio; > 0. */
    double max_ratio = 4.0;
  };

  RadialProfileEstimation()
    : GlobalShapeFeature<PointInT, pcl::Histogram<9>>("RadialProfileEstimation")
  {}

  /** Throws ParameterError naming the field for a value out of range. */
  void setParameters(const Parameters& parameters);
  const Parameters& getParameters() const { return parameters_; }

  /** The fitted circle after compute(): centre (x, y) and radius, in input units; radius is
   * infinite for collinear points. */
  const Eigen::Vector2d& getCentre() const { return centre_; }
  double getRadius() const { return radius_; }

protected:
  void computeFeature(PointCloudOut& output) override;

private:
  Parameters parameters_;
  Eigen::Vector2d centre_ = Eigen::Vector2d::Zero();
  double radius_ = 0.0;
};

}  // namespace pcl_grasp
