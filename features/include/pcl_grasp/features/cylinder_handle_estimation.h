#pragma once

#include <pcl_grasp/features/global_shape_feature.h>
#include <pcl_grasp/features/impl/convex_intersection.hpp>

#include <pcl/point_types.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace pcl_grasp
{
/** Feature 14 of the shape signature, the paper's rotation-based cylinder fit (section II.D,
 * Mug/Pitcher, second strategy): histogram[0] = 1 - exp(-c * ratio), ratio = handle points / all
 * finite points.
 *
 * Assumes Z is up (the frame UprightAlignment produces); yaw and the horizontal position are free.
 * Steps:
 * 1. The paper's 3D convex hull, seen from the top: the 2D convex hull of the points projected on
 *    z = 0 (the same polygon, computed directly), H. Its vertices are the outline, so the fit
 *    weights the object's shape rather than its sampling density. With fit_on_3d_hull the circle
 *    is fitted to the vertices of the 3D hull itself (pcl::ConvexHull), as in the paper. For the
 *    symmetry search H is simplified (vertices within 1e-3 of its size of the chord dropped).
 * 2. Symmetry: for rotation_steps angles in [0, pi) the mirror line through H's area centroid is
 *    tried, asymmetry = 1 - area(H intersect mirror(H)) / area(H); the best angle is refined by a
 *    golden-section search within one step; of several equally good lines (within kTieTolerance:
 *    a box, a cylinder) the one across which the top view is widest wins. The top view is turned
 *    about Z by the symmetry angle so that the mirror line becomes the Y axis: a handle then
 *    points along +Y or -Y.
 * 3. Circle: its radius is half the X extent of the outline's vertices, its centre on the mirror line at
 *    the middle of the X extent; the centre slides along Y to minimise the RMS radial error of the
 *    vertices (a scan then a golden-section search). Departure from the paper: the handle's
 *    vertices bias that fit towards the handle, so the fit is then repeated refit_iterations times
 *    on the vertices within the shell only (a trimmed fit).
 * 4. Handle points: ALL finite input points (not only hull vertices, which would make the ratio
 *    depend on how many vertices the hull has) whose horizontal distance from the cylinder axis
 *    exceeds radius * (1 + shell_width_fraction).
 *
 * Everything is relative to the fitted radius, so the value is scale-free; it does not depend on
 * the point order, and only through sampling noise on the density.
 *
 * The result is a function of the finite points, their indices and the parameters only, so each
 * thread keeps its last one, and the next other estimator given the same points and parameters
 * (the pipeline's mug grasp after the signature) copies it once instead of fitting again; an
 * estimator repeating its own fit (a benchmark loop) fits again. That keeps a copy of the last
 * points (28 bytes each with their index) per thread.
 *
 * Degenerate input: fewer than kMinPoints finite points, or a top view without area (all points
 * identical, on one vertical line or plane) is an InputError. Coplanar points whose top view has an
 * area (a flat horizontal object) are valid (with fit_on_3d_hull the fit then uses all points, as
 * qhull cannot build a flat 3D hull). For a box the circle through its long sides still leaves
 * its corners outside, which is why the paper saw boxes taken for mugs.
 *
 * \code
 * pcl_grasp::CylinderHandleEstimation<pcl::PointXYZ> handle;
 * handle.setInputCloud(cloud);
 * pcl::PointCloud<pcl::Histogram<1>> value;
 * handle.compute(value);
 * const pcl::Indices& handle_points = handle.getHandleIndices();
 * \endcode */
template <typename PointInT>
class CylinderHandleEstimation : public GlobalShapeFeature<PointInT, pcl::Histogram<1>>
{
public:
  using Ptr = std::shared_ptr<CylinderHandleEstimation<PointInT>>;
  using ConstPtr = std::shared_ptr<const CylinderHandleEstimation<PointInT>>;
  using PointCloudOut = typename GlobalShapeFeature<PointInT, pcl::Histogram<1>>::PointCloudOut;

  struct Parameters
  {
    /** Mirror-line angles tried in [0, pi), >= 4 (and at most 100000). 72 = 2.5 degree steps, then
     * refined within one step, so the handle ends within a fraction of a degree of Y. */
    int rotation_steps = 72;
    /** Width of the tolerance shell outside the cylinder, as a fraction of the radius, in
     * [0, 10]. 0.15 (6 mm on a 4 cm mug) keeps the wall's sampling and fitting noise, a slight
     * taper and the handle's root inside, and still leaves most of a handle outside. */
    double shell_width_fraction = 0.15;
    /** The paper's design parameter c of 1 - exp(-c ratio), > 0 and finite. The generated mug's handle
     * holds about 5% of its surface beyond the shell: 60 maps that to 0.95 (a handle half that size
     * still to 0.78), while 0.1% of stray points outside maps to 0.06. */
    double c = 60.0;
    /** Trimmed refits of the circle on the hull vertices within the shell, in [0, 100]. */
    int refit_iterations = 3;
    /** Fit the circle to the vertices of the 3D convex hull (pcl::ConvexHull, the paper's
     * literal method) rather than to those of the top view's outline. The top view, and so the
     * symmetry search, is the same; the values differ by sampling noise only (see the docs), but
     * qhull's 3D hull adds 20-50 ms for 5000 points; the whole default run takes a few ms. */
    bool fit_on_3d_hull = false;
  };

  /** Fewest finite points compute() accepts. */
  static constexpr std::size_t kMinPoints = 3;
  /** Mirror lines whose asymmetry is within this of the best count as equally good (then the
   * widest one across wins). A mug's other lines are worse by more than 0.1. */
  static constexpr double kTieTolerance = 0.005;

  CylinderHandleEstimation()
    : GlobalShapeFeature<PointInT, pcl::Histogram<1>>("CylinderHandleEstimation")
  {}

  /** Throws ParameterError naming the field for a value out of range. */
  void setParameters(const Parameters& parameters);
  const Parameters& getParameters() const { return parameters_; }

  /** The following are valid after compute(), in the input frame. */

  /** A point of the cylinder's axis, at the lowest z of the points. */
  const Eigen::Vector3d& getAxisPoint() const { return result_.axis_point; }
  /** The axis direction: +Z (the feature assumes an upright object). */
  const Eigen::Vector3d& getAxisDirection() const { return result_.axis_direction; }
  /** Radius of the fitted cylinder (input units). */
  double getRadius() const { return result_.radius; }
  /** Rotation about +Z (rad, counter-clockwise, in [0, pi)) that brought the top view's mirror
   * line onto the Y axis; the mirror line's direction in the input frame is (sin, cos, 0) of it. */
  double getSymmetryAngle() const { return result_.symmetry_angle; }
  /** Unit direction of the mirror line in the input frame, pointing towards the handle side (the
   * side holding the handle centroid; (sin, cos, 0) of the symmetry angle if there is no handle). */
  const Eigen::Vector3d& getSymmetryDirection() const { return result_.symmetry_direction; }
  /** Asymmetry of the top view at the symmetry angle, in [0, 1]: 0 is a perfect mirror image. */
  double getAsymmetry() const { return result_.asymmetry; }
  /** Indices into the input cloud of the points outside the shell (respects setIndices). */
  const pcl::Indices& getHandleIndices() const { return result_.handle_indices; }
  /** Handle points / finite points, in [0, 1]. */
  double getRatio() const { return result_.ratio; }
  /** Mean of the handle points; the axis point if there are none. */
  const Eigen::Vector3d& getHandleCentroid() const { return result_.handle_centroid; }

protected:
  void computeFeature(PointCloudOut& output) override;
  /** computeFeature() on the input's finite points, given with their indices in the input. */
  void computeFromPoints(const std::vector<Eigen::Vector3d>& points,
                         const pcl::Indices& point_indices, PointCloudOut& output);
  // The composite converts the finite points once and runs every block on them.
  template <typename>
  friend class ShapeSignatureEstimation;

private:
  /** Hull vertices (3D hull, or all points if the 3D hull is degenerate). */
  std::vector<Eigen::Vector3d> hullVertices(const std::vector<Eigen::Vector3d>& points) const;
  /** Counter-clockwise top-view hull polygon of the vertices, simplified; InputError if it has no
   * area. */
  std::vector<Eigen::Vector2d> topViewPolygon(const std::vector<Eigen::Vector3d>& vertices) const;
  /** Best mirror-line direction angle (from +X) of the polygon, in [0, pi). */
  double mirrorLineAngle(const std::vector<Eigen::Vector2d>& polygon,
                         const Eigen::Vector2d& centroid, double& asymmetry);
  /** Centre offset along Y minimising the RMS radial error of the points for a fixed radius.
   * guess (where the centre likely is) only speeds the search up: the answer is the same. */
  static double fitCentreY(const std::vector<Eigen::Vector2d>& points, double radius,
                           double y_min, double y_max, double guess);
  /** computeFromPoints() without the per-thread reuse of the last result. */
  void fit(const std::vector<Eigen::Vector3d>& points, const pcl::Indices& point_indices);

  /** Everything compute() gives, so that it can be kept and reused as a whole. */
  struct Result
  {
    Eigen::Vector3d axis_point = Eigen::Vector3d::Zero();
    Eigen::Vector3d axis_direction = Eigen::Vector3d::UnitZ();
    double radius = 0.0;
    double symmetry_angle = 0.0;
    Eigen::Vector3d symmetry_direction = Eigen::Vector3d::UnitY();
    double asymmetry = 0.0;
    pcl::Indices handle_indices;
    double ratio = 0.0;
    Eigen::Vector3d handle_centroid = Eigen::Vector3d::Zero();
    float value = 0.f;
  };

  Parameters parameters_;
  Result result_;

  // Reused between calls: the symmetry search clips about a hundred polygons.
  std::vector<Eigen::Vector2d> mirrored_, clipped_;
  convex_intersection::ClipRing clip_ring_;
};

}  // namespace pcl_grasp
