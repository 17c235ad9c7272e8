#pragma once

#include <pcl_grasp/features/global_shape_feature.h>

#include <pcl/point_types.h>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <memory>
#include <vector>

namespace pcl_grasp
{
/** Features 4-9 of the shape signature: how much the object tapers along X, Y and Z of the input
 * frame (the aligned object: Z up, as UprightAlignment gives, X the principal horizontal axis with
 * normalize_yaw).
 *
 * For each axis a with extent E = max - min of the points' coordinates along it, two end slices
 * of thickness t are counted: lower = #{points with min <= c <= min + t}, upper =
 * #{points with max - t <= c <= max}. t starts at initial_slice_fraction * E and grows by that same
 * amount (t_k = k * initial_slice_fraction * E, k = 1, 2, ...; the smallest such k is found from
 * order statistics, not by stepping, so a tiny fraction costs no more than a large one) until both
 * slices hold at least min_points_per_slice points (the paper's rule: a tip holds too few points
 * for a meaningful count in a thin slice), or until t reaches E / 2, where the two slices cover
 * every point and the counts are used as they are. The taper is lower / (lower + upper), in [0, 1]:
 * - 0.5: the ends are alike (a cylinder along its axis, any shape symmetric about the mid-plane);
 * - above 0.5: more points at the lower end, e.g. a cone standing on its base along Z, near 1;
 * - below 0.5: more at the upper end, e.g. a cone standing on its apex. (A cup, wider at the rim,
 *   still counts more at the bottom, where its base and floor lie.)
 * histogram[0], [1], [2] are these tapers for X, Y and Z. The paper has six numbers for features
 * 4-9 ("ratio of number of points on lower and upper ends of X, Y and Z") but three bounded
 * tapers say all that lower against upper can; histogram[3], [4], [5] are instead the fraction of
 * all points that lie in either end slice along X, Y and Z (#(lower or upper) / n, in [0, 1]):
 * how much of the object sits at its ends (high for a box across its short side, about 2 t / E
 * for an even spread).
 * Counting is on the points' surface density, so a value reflects the area in each slice, not its
 * width alone.
 *
 * Scale-free (t is relative to the extent), independent of the point order, and nearly independent
 * of the density (only the absolute min_points_per_slice depends on it, as in the paper).
 *
 * Fewer than 2 * min_points_per_slice finite points, or all points identical, is an InputError.
 * An axis along which every point has the same coordinate (coplanar or collinear points) has
 * E = 0: both slices hold every point, its taper is 0.5 (none) and its end fraction 1, defined
 * values.
 *
 * \code
 * pcl_grasp::TaperEstimation<pcl::PointXYZ> taper;
 * taper.setInputCloud(aligned);
 * pcl::PointCloud<pcl::Histogram<6>> values;
 * taper.compute(values);
 * const float z_taper = values[0].histogram[2];
 * \endcode */
template <typename PointInT>
class TaperEstimation : public GlobalShapeFeature<PointInT, pcl::Histogram<6>>
{
public:
  using Ptr = std::shared_ptr<TaperEstimation<PointInT>>;
  using ConstPtr = std::shared_ptr<const TaperEstimation<PointInT>>;
  using PointCloudOut = typename GlobalShapeFeature<PointInT, pcl::Histogram<6>>::PointCloudOut;

  struct Parameters
  {
    /** First slice thickness and growth step, as a fraction of the extent along the axis, in
     * (0, 0.5]. 0.05: thin enough that a cone's tip and base differ clearly, thick enough that a
     * few thousand points give stable counts. */
    double initial_slice_fraction = 0.05;
    /** Points each end slice must hold before the slice stops growing, in [1, kMaxPointsPerSlice].
     * The paper's 10. compute() needs at least twice as many finite points. */
    std::size_t min_points_per_slice = 10;
  };

  static constexpr std::size_t kMaxPointsPerSlice = std::size_t{1} << 30;

  TaperEstimation() : GlobalShapeFeature<PointInT, pcl::Histogram<6>>("TaperEstimation") {}

  /** Throws ParameterError naming the field for a value out of range. */
  void setParameters(const Parameters& parameters);
  const Parameters& getParameters() const { return parameters_; }

  /** Final slice thickness per axis (X, Y, Z; input units) after compute(). */
  const Eigen::Vector3d& getSliceThickness() const { return slice_thickness_; }
  /** Points in the lower / upper end slice per axis (X, Y, Z) after compute(). */
  const std::array<std::size_t, 3>& getLowerCounts() const { return lower_counts_; }
  const std::array<std::size_t, 3>& getUpperCounts() const { return upper_counts_; }
  /** Points in either end slice per axis (X, Y, Z) after compute(). */
  const std::array<std::size_t, 3>& getEndCounts() const { return end_counts_; }
  /** Minimum and maximum coordinates of the points used, after compute(). */
  const Eigen::Vector3d& getMinimum() const { return minimum_; }
  const Eigen::Vector3d& getMaximum() const { return maximum_; }

protected:
  void computeFeature(PointCloudOut& output) override;
  /** computeFeature() on the input's finite points, given. */
  void computeFromPoints(const std::vector<Eigen::Vector3d>& points, PointCloudOut& output);
  // The composite converts the finite points once and runs every block on them.
  template <typename>
  friend class ShapeSignatureEstimation;

private:
  /** Grows the slices along one axis; fills the side results for that axis. */
  void sliceAxis(const std::vector<Eigen::Vector3d>& points, int axis);

  Parameters parameters_;
  Eigen::Vector3d slice_thickness_ = Eigen::Vector3d::Zero();
  std::array<std::size_t, 3> lower_counts_{};
  std::array<std::size_t, 3> upper_counts_{};
  std::array<std::size_t, 3> end_counts_{};
  Eigen::Vector3d minimum_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d maximum_ = Eigen::Vector3d::Zero();
  // Buffers kept between calls: fresh ones cost a page fault per 4 KiB on every compute().
  std::vector<double> coordinates_scratch_, tail_scratch_;
};

}  // namespace pcl_grasp
