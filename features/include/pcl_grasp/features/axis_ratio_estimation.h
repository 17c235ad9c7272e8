#pragma once

#include <pcl_grasp/features/global_shape_feature.h>

#include <pcl/point_types.h>

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace pcl_grasp
{
/** Features 1-3 of the shape signature: the ratios of the object's axis lengths,
 * histogram[0] = minor / major, histogram[1] = middle / major, histogram[2] = minor / middle.
 *
 * The axes are the eigenvectors of the covariance of the points (PCA), or, with
 * use_principal_axes = false, the X, Y and Z axes of the input frame (the paper's axis-aligned
 * extents, for input already aligned, e.g. by UprightAlignment with normalize_yaw). The length
 * along an axis is a robust extent: the distance between the extent_trim_fraction and the
 * 1 - extent_trim_fraction quantiles of the points' coordinates along it, so that a few outliers do
 * not set it. The three lengths are then sorted (major >= middle >= minor), so every ratio is in
 * [0, 1] whichever axis is the longest. The lengths are in the input's units and the ratios are
 * scale-free.
 *
 * Degenerate input: all points identical, or a middle length of at most 1e-5 of the major one
 * (the points lie on a line), is an InputError. Coplanar points are a valid flat object: a minor
 * length of at most 1e-5 of the major one is taken as 0, giving histogram[0] = histogram[2] = 0.
 *
 * Sampling noise tilts the covariance's eigenvectors of a box by about a degree (for 5000 points),
 * and a tilt of a degree lengthens the extent across a long side by 1.7% of that side. With
 * refine_axes, each pair of PCA axes is therefore turned within its plane, by up to 4 degrees, to
 * the angle that minimises the product of the two robust extents (a local minimum-area bounding
 * rectangle); a pattern search from 2 degrees down to 1/8 degree, one pass over the three planes,
 * on the points that can reach either end's quantile within 4 degrees.
 *
 * PCA axes are only defined up to rotation where two covariance eigenvalues coincide (a cube, a
 * sphere, the horizontal axes of a cylinder); the lengths there are those along whichever
 * directions the solver (and the refinement) returns, which for round shapes is harmless.
 *
 * \code
 * pcl_grasp::AxisRatioEstimation<pcl::PointXYZ> axes;
 * axes.setInputCloud(cloud);
 * pcl::PointCloud<pcl::Histogram<3>> ratios;
 * axes.compute(ratios);
 * const float elongation = ratios[0].histogram[1];
 * \endcode */
template <typename PointInT>
class AxisRatioEstimation : public GlobalShapeFeature<PointInT, pcl::Histogram<3>>
{
public:
  using Ptr = std::shared_ptr<AxisRatioEstimation<PointInT>>;
  using ConstPtr = std::shared_ptr<const AxisRatioEstimation<PointInT>>;
  using PointCloudOut = typename GlobalShapeFeature<PointInT, pcl::Histogram<3>>::PointCloudOut;

  struct Parameters
  {
    /** Measure along the PCA axes of the points; false: along X, Y and Z of the input frame. */
    bool use_principal_axes = true;
    /** Fraction of the points left out at each end of an axis when measuring its length, in
     * [0, 0.25). 0.01 (the 1st to 99th percentile) ignores up to 1% stray points per end, yet a
     * sampled box keeps its true sides (its end faces hold far more than 1% of the points) and a
     * sampled sphere loses only 2% of its diameter on every axis alike. */
    double extent_trim_fraction = 0.01;
    /** Turn the PCA axes to the locally smallest extents (see above); only with
     * use_principal_axes. */
    bool refine_axes = true;
  };

  /** Fewest finite points compute() accepts. */
  static constexpr std::size_t kMinPoints = 3;

  AxisRatioEstimation() : GlobalShapeFeature<PointInT, pcl::Histogram<3>>("AxisRatioEstimation") {}

  /** Throws ParameterError naming the field for a value out of range. */
  void setParameters(const Parameters& parameters);
  const Parameters& getParameters() const { return parameters_; }

  /** Axis lengths (input units) after compute(): major, middle, minor. */
  const Eigen::Vector3d& getAxisLengths() const { return axis_lengths_; }
  /** Unit axes after compute(), columns in the order of getAxisLengths() (major, middle, minor);
   * a right-handed frame. */
  const Eigen::Matrix3d& getAxes() const { return axes_; }
  /** Mean of the finite points used, after compute(). */
  const Eigen::Vector3d& getCentroid() const { return centroid_; }

protected:
  void computeFeature(PointCloudOut& output) override;
  /** computeFeature() on the input's finite points, given. */
  void computeFromPoints(const std::vector<Eigen::Vector3d>& points, PointCloudOut& output);
  // The composite converts the finite points once and runs every block on them.
  template <typename>
  friend class ShapeSignatureEstimation;

private:
  /** Candidate axes as columns: PCA eigenvectors or the identity. */
  Eigen::Matrix3d candidateAxes(const std::vector<Eigen::Vector3d>& points) const;
  /** Turns the columns of axes pairwise to the smallest extents. */
  void refineAxes(const std::vector<Eigen::Vector3d>& points, Eigen::Matrix3d& axes) const;
  /** Robust extent of the points along a unit axis. */
  double robustExtent(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& axis,
                      std::vector<double>& scratch) const;
  /** Robust extent of the values (reordered in place). */
  double robustExtent(std::vector<double>& values) const;

  Parameters parameters_;
  Eigen::Vector3d axis_lengths_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d centroid_ = Eigen::Vector3d::Zero();
  // Buffers kept between calls: fresh ones cost a page fault per 4 KiB on every compute().
  mutable std::vector<double> values_scratch_, along_u_scratch_, along_v_scratch_, tail_scratch_,
      reach_scratch_, shifted_scratch_;
};

}  // namespace pcl_grasp
