#pragma once

#include <pcl_grasp/features/global_shape_feature.h>
#include <pcl_grasp/features/projected_ends.h>

#include <pcl/point_types.h>

#include <Eigen/Core>

#include <array>
#include <memory>
#include <vector>

namespace pcl_grasp
{
/** A circle fitted to one projected end. */
struct ProjectedCircle
{
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< XY, input units
  double radius = 0.0;                               ///< input units
  /** RMS of the outline points' radial residuals |p - centre| - radius, over radius. */
  double relative_rmse = 0.0;
};

/** Features 10-11 of the shape signature: how circular the cross-sections of the object's two
 * ends are. histogram[0] is the lower end (the base), histogram[1] the upper end (the rim or top).
 *
 * Each end is a slice along Z (EndSliceParameters: 10% of the height, grown to hold at least 10
 * points), projected onto the XY plane; its outline is sampled as the farthest point from the
 * slice's centroid in each of outline_sectors angular sectors, kept if it lies on the slice's
 * convex hull boundary (a sampled end is a filled cap plus a ring of wall, and only its outline is
 * the cross-section's shape). A circle is fitted to the
 * outline by least squares of the geometric (radial) residuals: the algebraic Kasa fit as the
 * start, refined by damped Gauss-Newton. The error e = RMS(residuals) / radius is scale-free and
 * the value is 2 / (1 + e^(-c e)) - 1 = tanh(c e / 2): the paper's logistic 1 / (1 + e^(-c e)),
 * which is 0.5 for a perfect fit, rescaled to [0, 1) so that a perfect circle gives 0.
 *
 * A partial view's arc (one side of a cylinder) is fitted as well as a full circle: the fit does
 * not need the whole circumference.
 *
 * Input frame: Z up (as UprightAlignment gives); the XY position and the yaw do not matter.
 * Degenerate input: an end whose points lie on a line in XY (a vertical sheet) has no finite
 * circle: its value is defined as 1 and its circle has radius +inf and relative_rmse +inf. Fewer
 * than min_slice_points points in an end within max_slice_fraction of the height, all points
 * identical, or an end projecting onto a single XY point is an InputError.
 *
 * \code
 * pcl_grasp::ProjectedCircleFit<pcl::PointXYZ> circles;
 * circles.setInputCloud(upright_cloud);
 * pcl::PointCloud<pcl::Histogram<2>> values;
 * circles.compute(values);
 * const double rim_radius = circles.getCircles()[1].radius;
 * \endcode */
template <typename PointInT>
class ProjectedCircleFit : public GlobalShapeFeature<PointInT, pcl::Histogram<2>>
{
public:
  using Ptr = std::shared_ptr<ProjectedCircleFit<PointInT>>;
  using ConstPtr = std::shared_ptr<const ProjectedCircleFit<PointInT>>;
  using PointCloudOut = typename GlobalShapeFeature<PointInT, pcl::Histogram<2>>::PointCloudOut;

  struct Parameters
  {
    EndSliceParameters ends;
    /** The paper's design parameter c of the logistic, > 0 and finite. With 15, a sampled
     * cylinder's ends (e about 0.002) give about 0.02 and a square's (e = 0.105, the RMS of
     * 1 / cos over a quadrant) give 0.66, while values stay graded rather than binary. */
    double c = 15.0;
  };

  ProjectedCircleFit() : GlobalShapeFeature<PointInT, pcl::Histogram<2>>("ProjectedCircleFit") {}

  /** Throws ParameterError naming the field for a value out of range. */
  void setParameters(const Parameters& parameters);
  const Parameters& getParameters() const { return parameters_; }

  /** After compute(): the fitted circles of the lower (0) and upper (1) ends. */
  const std::array<ProjectedCircle, 2>& getCircles() const { return circles_; }
  /** After compute(): the ends' slices and outlines the circles were fitted to. */
  const std::array<ProjectedEnd, 2>& getEnds() const { return ends_; }

  /** Least-squares geometric circle through at least 3 non-collinear 2D points (InputError for
   * fewer than 3). */
  static ProjectedCircle fitCircle(const std::vector<Eigen::Vector2d>& points);

protected:
  void computeFeature(PointCloudOut& output) override;
  /** computeFeature() on the input's finite points (points_count of them) with their ends
   * already extracted with parameters_.ends. */
  void computeFromEnds(std::size_t points_count, const std::array<ProjectedEnd, 2>& ends,
                       PointCloudOut& output);
  // The composite converts the finite points once and runs every block on them.
  template <typename>
  friend class ShapeSignatureEstimation;

private:
  Parameters parameters_;
  std::array<ProjectedCircle, 2> circles_;
  std::array<ProjectedEnd, 2> ends_;
};

}  // namespace pcl_grasp
