#pragma once

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace pcl_grasp
{
/** How ProjectedCircleFit and ProjectedRectangleFit cut the two ends of an object along Z and
 * turn each into a 2D outline (features 10-13). */
struct EndSliceParameters
{
  /** Thickness of each end slice as a fraction of the object's height (z extent), in
   * (0, max_slice_fraction]. 0.1 keeps the rim or base of a vessel without its body's taper. */
  double slice_fraction = 0.1;
  /** A slice grows past slice_fraction until it holds min_slice_points points (the paper's
   * rule), but never past this fraction of the height, in (0, 1]: beyond the middle a slice would
   * no longer be an end. */
  double max_slice_fraction = 0.5;
  /** Fewest points an end slice must hold (the paper's 10), >= 5. */
  int min_slice_points = 10;
  /** Angular sectors, about the slice's XY centroid, in which the outline is sampled (one point,
   * the farthest, per non-empty sector), in [8, 3600]. 48 sectors (7.5 degrees) sample an outline
   * finely enough that a square's corners and a circle's curvature both show, yet each sector
   * still holds a point of the outline at half the density of a 5000-point object (more sectors
   * made the values more sensitive to the density); the count does not depend on the density. */
  int outline_sectors = 48;
  /** A sector's point joins the outline only if it lies within this fraction of the slice's
   * radius (largest distance from its centroid) of the slice's convex hull boundary, in [0, 1].
   * A sector with no outline point in it (a sparse wall at half density) would otherwise add a
   * point of the filled cap. 0.01 (0.4 mm on a 40 mm can) gave the values least sensitive to
   * the density on the generated objects; raise it for noisy scans, whose outermost points are
   * scattered more than that about the hull. */
  double outline_tolerance = 0.01;
};

/** Throws ParameterError, naming class_name and the field, for a value out of range. */
void
validateEndSliceParameters(const EndSliceParameters& parameters, const std::string& class_name);

/** The parameters of a fit to the projected ends: the end slices, and the design parameter c of
 * fitErrorToFeature (finite, > 0). Throws ParameterError naming class_name and the field. */
void
validateProjectedFitParameters(const EndSliceParameters& ends, double c,
                               const std::string& class_name);

/** One end of the object, projected onto the XY plane. */
struct ProjectedEnd
{
  double z_low = 0.0;           ///< z range of the slice (input units)
  double z_high = 0.0;
  std::size_t slice_points = 0; ///< points in the slice
  /** The outline: for each non-empty sector about the slice's XY centroid, the slice's point
   * farthest from the centroid, if it is near the convex hull's boundary (outline_tolerance).
   * All the slice's points if fewer than 5 such points are found. */
  std::vector<Eigen::Vector2d> outline;
  /** The slice's points lie on a line in XY (their smaller XY spread is at most 1e-5 of the
   * larger), e.g. a vertical sheet; the outline is then all the slice's points. */
  bool collinear = false;
};

/** The lower (index 0) and upper (index 1) ends of points along Z.
 *
 * Slice i holds the points within t_i of its end of the z range, with
 * t_i = max(slice_fraction * height, distance from the end to its min_slice_points-th point), so
 * that it holds at least min_slice_points points. Throws InputError, naming class_name, when
 * t_i would exceed max_slice_fraction * height, or when an end's points all project onto one XY
 * point. A flat object (height 0) has both ends equal to the whole object. */
std::array<ProjectedEnd, 2>
extractProjectedEnds(const std::vector<Eigen::Vector3d>& points,
                     const EndSliceParameters& parameters, const std::string& class_name);

/** The paper's logistic, 1 / (1 + e^(-c x)), rescaled from [0.5, 1) to [0, 1) so that a perfect
 * fit (x = 0) gives 0: 2 / (1 + e^(-c x)) - 1 = tanh(c x / 2). x >= 0. */
double
fitErrorToFeature(double relative_rmse, double c);

}  // namespace pcl_grasp
