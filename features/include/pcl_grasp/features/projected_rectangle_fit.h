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
/** A rectangle fitted to one projected end. */
struct ProjectedRectangle
{
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< XY, input units
  /** Side lengths (input units): size.x() along the direction angle_rad, the longer one. */
  Eigen::Vector2d size = Eigen::Vector2d::Zero();
  double angle_rad = 0.0;  ///< direction of the long side from +X, in [0, pi)
  /** RMS of the outline points' distances to the nearest side, over the half-diagonal. */
  double relative_rmse = 0.0;
};

/** Features 12-13 of the shape signature: how rectangular the cross-sections of the object's two
 * ends are. histogram[0] is the lower end (the base), histogram[1] the upper end.
 *
 * The ends and their outlines are those of ProjectedCircleFit (EndSliceParameters). The
 * rectangle is the minimum-area rectangle enclosing the outline (rotating calipers,
 * cv::minAreaRect); the residual of an outline point is its distance to the nearest side. The
 * error e = RMS(residuals) / half-diagonal is scale-free and the value is
 * 2 / (1 + e^(-c e)) - 1 = tanh(c e / 2), the paper's logistic rescaled so that a perfect
 * rectangle gives 0 (see ProjectedCircleFit). A circle's outline gives e = 0.094 (the RMS of
 * 1 - cos over a quadrant, over sqrt 2).
 *
 * The minimum-area rectangle rather than a least-squares one: it is unique, needs no start, and
 * for an outline that is a rectangle it is that rectangle; for other shapes it is the paper's
 * "best fit" up to the choice of residual, which the RMS then measures.
 *
 * Input frame: Z up; the XY position and the yaw do not matter. Degenerate input: an end whose
 * points lie on a line in XY is a rectangle of zero width with every point on a side: its value is
 * defined as 0 (the limit of a thin sheet), its rectangle spans the points along the line, with
 * size.y() = 0. Other bad input as in ProjectedCircleFit (InputError).
 *
 * \code
 * pcl_grasp::ProjectedRectangleFit<pcl::PointXYZ> rectangles;
 * rectangles.setInputCloud(upright_cloud);
 * pcl::PointCloud<pcl::Histogram<2>> values;
 * rectangles.compute(values);
 * const Eigen::Vector2d base_size = rectangles.getRectangles()[0].size;
 * \endcode */
template <typename PointInT>
class ProjectedRectangleFit : public GlobalShapeFeature<PointInT, pcl::Histogram<2>>
{
public:
  using Ptr = std::shared_ptr<ProjectedRectangleFit<PointInT>>;
  using ConstPtr = std::shared_ptr<const ProjectedRectangleFit<PointInT>>;
  using PointCloudOut = typename GlobalShapeFeature<PointInT, pcl::Histogram<2>>::PointCloudOut;

  struct Parameters
  {
    EndSliceParameters ends;
    /** The paper's design parameter c of the logistic, > 0 and finite. 15, as for the circle:
     * a sampled box's ends give about 0.01 and a circle's (e = 0.094) about 0.6. */
    double c = 15.0;
  };

  ProjectedRectangleFit()
    : GlobalShapeFeature<PointInT, pcl::Histogram<2>>("ProjectedRectangleFit")
  {}

  /** Throws ParameterError naming the field for a value out of range. */
  void setParameters(const Parameters& parameters);
  const Parameters& getParameters() const { return parameters_; }

  /** After compute(): the fitted rectangles of the lower (0) and upper (1) ends. */
  const std::array<ProjectedRectangle, 2>& getRectangles() const { return rectangles_; }
  /** After compute(): the ends' slices and outlines the rectangles were fitted to. */
  const std::array<ProjectedEnd, 2>& getEnds() const { return ends_; }

  /** Minimum-area rectangle of at least 3 2D points and its relative RMS error (InputError for
   * fewer than 3). */
  static ProjectedRectangle fitRectangle(const std::vector<Eigen::Vector2d>& points);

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
  /** The zero-width rectangle spanning collinear points. */
  static ProjectedRectangle segmentRectangle(const std::vector<Eigen::Vector2d>& points);

  Parameters parameters_;
  std::array<ProjectedRectangle, 2> rectangles_;
  std::array<ProjectedEnd, 2> ends_;
};

}  // namespace pcl_grasp
