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
/** Feature 14, the paper's first (Hough transform) strategy: histogram[0] = 1 - e^(-c ratio), ratio
 * the larger, over the X-Z and Y-Z projections, of the fraction of points outside the body's
 * boundary lines.
 *
 * Assumes the frame UprightAlignment produces (Z up, the body's sides roughly vertical); yaw
 * normalisation is not needed, the two projections cover a handle along X or Y (and both see one
 * in between). For each projection (u = x or y against v = z):
 * 1. the points are rasterised into a binary image of raster_resolution pixels along the longer
 *    side of their bounding box (pixel size s), closed (dilate + erode) with a disc of radius
 *    ceil(closing_spacing_factor * d90 / s), d90 the 90th percentile of the 2D nearest-neighbour
 *    distances, and holes smaller than hole_fill_fraction of the silhouette filled, so that the
 *    gaps of a sparse sampling close but a handle's hole stays open;
 * 2. the edge map is the inner boundary of the silhouette (image minus its 3x3 erosion), and
 *    cv::HoughLines runs on it at hough_rho_resolution_px and hough_theta_resolution_rad, with a
 *    vote threshold of max(hough_threshold_fraction * object height, hough_min_votes_fraction *
 *    raster_resolution) pixels;
 * 3. lines within max_line_tilt_rad of vertical are kept (strongest of each cluster closer than
 *    2.5 pixels over the object's height), and split by the side of the centre of mass they pass;
 * 4. on each side the boundary is the innermost line that leaves at most max_outside_fraction of
 *    the points outside it (else the line leaving the fewest); no line: no boundary on that side;
 * 5. a point is outside when it lies beyond a boundary, away from the centre of mass, by more than
 *    max(boundary_margin_fraction * projection width, s); ratio = outside points / all points;
 *    the handle side is the side with more outside points.
 * A projection is asymmetric (the paper's "low symmetry") when its ratio exceeds
 * asymmetry_ratio_threshold. The handle points are the points outside on the handle side of the
 * asymmetric projection, or, when both are, outside both (if no point is, those of the projection
 * with the larger ratio). The approach direction is the perpendicular of the handle-side boundary
 * pointing from the handle towards the body, for both asymmetric projections their ratio-weighted
 * sum, normalised.
 *
 * Scale-free (every length is relative to the projection's extent) and order-free. Degenerate
 * input: fewer than kMinPoints finite points or all points identical is an InputError. A flat or
 * collinear object is a defined value: a projection without height (or width) yields no boundary
 * lines, hence ratio 0; a projection of zero extent is skipped (ratio 0).
 *
 * \code
 * pcl_grasp::HoughHandleEstimation<pcl::PointXYZ> hough;
 * hough.setInputCloud(aligned);
 * pcl::PointCloud<pcl::Histogram<1>> value;
 * hough.compute(value);
 * if (hough.hasHandle())
 *   grasp_at(hough.getHandleCentroid(), hough.getApproachDirection());
 * \endcode */
template <typename PointInT>
class HoughHandleEstimation : public GlobalShapeFeature<PointInT, pcl::Histogram<1>>
{
public:
  using Ptr = std::shared_ptr<HoughHandleEstimation<PointInT>>;
  using ConstPtr = std::shared_ptr<const HoughHandleEstimation<PointInT>>;
  using PointCloudOut = typename GlobalShapeFeature<PointInT, pcl::Histogram<1>>::PointCloudOut;

  struct Parameters
  {
    /** Pixels along the longer side of a projection's bounding box, in [16, 4096]. 128 resolves a
     * mug's handle hole (about 25 pixels) with a few thousand points. */
    int raster_resolution = 128;
    /** Closing radius in nearest-neighbour distances of the projected points (their 90th
     * percentile), in [0, 10]; 0 disables the closing. */
    double closing_spacing_factor = 2.0;
    /** Holes in the silhouette smaller than this fraction of its area are filled (sampling gaps;
     * a mug's handle hole is about 9% of its silhouette), in [0, 1]. */
    double hole_fill_fraction = 0.02;
    /** Hough distance resolution, pixels, in (0, 10]. */
    double hough_rho_resolution_px = 1.0;
    /** Hough angle resolution, rad, in (0, 0.2]; 1 degree. */
    double hough_theta_resolution_rad = 0.017453292519943295;
    /** Least votes, as a fraction of the object's height in pixels, in (0, 1]. 0.3: a mug's body
     * edge behind the handle keeps about 70% of its pixels, a bottle's neck only about 17%. */
    double hough_threshold_fraction = 0.2;
    /** Least votes also at least this fraction of raster_resolution, in (0, 1], so that a flat
     * object (a plate, 10 pixels high) gives no spurious lines. */
    double hough_min_votes_fraction = 0.1;
    /** Largest angle of a boundary line from vertical, rad, in (0, pi/2). 0.35 (20 degrees)
     * takes a cup's 7 degree taper, not a bowl's slope. */
    double max_line_tilt_rad = 0.35;
    /** Lines on one side closer than this fraction of the projection's width (at least 2.5
     * pixels) at both the bottom and the top of the object are one edge; the strongest stands for
     * it. In [0, 0.5]. 0.05 merges the Hough lines of one slightly noisy or tapered wall, not a
     * handle's outer edge and the wall behind it. */
    double line_cluster_fraction = 0.05;
    /** A boundary has at least this fraction of the votes of the strongest qualifying line on its
     * side, in [0, 1]; among those the innermost is taken, so that a straight handle's outer edge
     * does not win over the (partly hidden) body wall. */
    double min_relative_votes = 0.5;
    /** A boundary leaves at most this fraction of the points outside, in (0, 1]. 0.1: a mug's
     * handle holds about 6% of its surface; a line along a bottle's shoulder leaves 13% out. */
    double max_outside_fraction = 0.1;
    /** Margin beyond a boundary, as a fraction of the projection's width, in [0, 0.5]. */
    double boundary_margin_fraction = 0.03;
    /** Ratio above which a projection is asymmetric, in [0, 1). */
    double asymmetry_ratio_threshold = 0.01;
    /** Design parameter c of 1 - e^(-c ratio), finite, > 0. 60: a mug's ratio of about 0.04 gives
     * about 0.9, a ratio of 0.001 (stray points) about 0.06. */
    double c = 50.0;
  };

  /** A body boundary in a projection: the points (u, v) with
   * (u - com_u) cos(angle_rad) + (v - com_v) sin(angle_rad) = distance, (u, v) = (x, z) or (y, z)
   * of the input frame, com the centre of mass; distance >= 0 in input units. */
  struct BoundaryLine
  {
    bool found = false;
    double distance = 0.0;
    double angle_rad = 0.0;
    int votes = 0;  ///< Hough accumulator value, pixels
  };

  /** The result of one projection. */
  struct Projection
  {
    /** lines[0] on the -u side of the centre of mass, lines[1] on the +u side. */
    std::array<BoundaryLine, 2> lines;
    double outside_ratio = 0.0;  ///< points outside either boundary / all points
    bool asymmetric = false;
    int handle_side = 1;  ///< +1 or -1: the side with more outside points
  };

  enum ProjectionIndex
  {
    kXZ = 0,
    kYZ = 1
  };

  /** Fewest finite points compute() accepts. */
  static constexpr std::size_t kMinPoints = 10;

  HoughHandleEstimation()
    : GlobalShapeFeature<PointInT, pcl::Histogram<1>>("HoughHandleEstimation")
  {}

  /** Throws ParameterError naming the field for a value out of range. */
  void setParameters(const Parameters& parameters);
  const Parameters& getParameters() const { return parameters_; }

  /** After compute(): the X-Z (kXZ) and Y-Z (kYZ) projections. */
  const Projection& getProjection(int which) const { return projections_.at(which); }
  /** True when at least one projection is asymmetric. */
  bool hasHandle() const { return projections_[kXZ].asymmetric || projections_[kYZ].asymmetric; }
  /** Indices into the input cloud of the handle points (empty without a handle), ascending. */
  const pcl::Indices& getHandleIndices() const { return handle_indices_; }
  /** Mean of the handle points; the centre of mass when there are none. */
  const Eigen::Vector3d& getHandleCentroid() const { return handle_centroid_; }
  /** Unit approach direction (from the handle towards the body); -X without a handle. */
  const Eigen::Vector3d& getApproachDirection() const { return approach_direction_; }
  /** Mean of the finite points used. */
  const Eigen::Vector3d& getCentroid() const { return centroid_; }

protected:
  void computeFeature(PointCloudOut& output) override;

private:
  /** Analyses one projection (u = points' coordinate `axis`, v = z); fills `outside` with, per
   * point, whether it is outside on the projection's handle side. */
  Projection analyseProjection(const std::vector<Eigen::Vector3d>& points, int axis,
                               std::vector<char>& outside) const;
  /** The perpendicular of the handle-side boundary of a projection, towards the body, in 3D. */
  static Eigen::Vector3d inwardNormal(const Projection& projection, int axis);

  Parameters parameters_;
  std::array<Projection, 2> projections_{};
  pcl::Indices handle_indices_;
  Eigen::Vector3d handle_centroid_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d approach_direction_ = -Eigen::Vector3d::UnitX();
  Eigen::Vector3d centroid_ = Eigen::Vector3d::Zero();
};

}  // namespace pcl_grasp
