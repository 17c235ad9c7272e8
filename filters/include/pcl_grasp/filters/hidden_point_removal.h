#pragma once

#include <pcl/filters/filter_indices.h>

#include <Eigen/Core>

#include <memory>

namespace pcl_grasp
{
/** Parameters of HiddenPointRemoval, outside the class template so that a configuration reader can
 * fill them without choosing a point type. */
struct HiddenPointRemovalParameters
{
  /** Camera centre, in the cloud's frame, metres; finite. */
  Eigen::Vector3f viewpoint = Eigen::Vector3f::Zero();
  /** Radius of the flipping sphere as a multiple of the largest viewpoint-to-point distance; > 1.
   * Katz et al.'s R: a larger radius keeps more points (at 1 only the nearest ones survive; the
   * paper's examples lie between 10 and 10^5). */
  double radius_factor = 100.0;
};

/** The points of a cloud that a camera at a viewpoint sees, by the hidden-point-removal operator of
 * Katz, Tal and Basri, "Direct visibility of point sets" (SIGGRAPH 2007).
 *
 * Each point p (relative to the viewpoint C) is flipped about a sphere of radius R around C,
 * p' = p + 2 (R - |p|) p / |p|; p is visible when p' is a vertex of the convex hull of the flipped
 * points and C (pcl::ConvexHull). The input should be a dense sample of the surface: the operator
 * decides visibility from the points alone, without normals or a mesh.
 *
 * Only the points selected by setIndices are considered; the output keeps their order (indices in
 * ascending input order), and removed indices are the others. Throws InputError for an empty
 * selection, fewer than 4 points, a non-finite point (remove NaN first, e.g.
 * pcl::removeNaNFromPointCloud), a point at the viewpoint, a viewpoint inside the convex hull of
 * the points (HPR is defined for a camera outside the object) or a degenerate (flat) configuration;
 * ParameterError for a non-finite viewpoint or radius_factor not > 1.
 *
 * \code
 * pcl_grasp::HiddenPointRemoval<pcl::PointXYZ> hpr;
 * hpr.setParameters({camera_position, 100.0});
 * hpr.setInputCloud(dense_sample);
 * pcl::Indices visible;
 * hpr.filter(visible);
 * \endcode */
template <typename PointT>
class HiddenPointRemoval : public pcl::FilterIndices<PointT>
{
public:
  using Ptr = std::shared_ptr<HiddenPointRemoval<PointT>>;
  using ConstPtr = std::shared_ptr<const HiddenPointRemoval<PointT>>;
  using PointCloud = typename pcl::FilterIndices<PointT>::PointCloud;
  using Parameters = HiddenPointRemovalParameters;

  explicit HiddenPointRemoval(bool extract_removed_indices = false)
    : pcl::FilterIndices<PointT>(extract_removed_indices)
  {
    this->filter_name_ = "HiddenPointRemoval";
  }

  /** Throws ParameterError for a non-finite viewpoint or radius_factor not a finite number > 1. */
  void setParameters(const Parameters& parameters);
  const Parameters& getParameters() const { return parameters_; }

  /** pcl::FilterIndices::filter, but a missing input cloud is an InputError rather than PCL's
   * logged no-op. setNegative(true) gives the hidden points instead. */
  void filter(PointCloud& output);
  void filter(pcl::Indices& indices);

  static const char* getClassName() { return "HiddenPointRemoval"; }

protected:
  void applyFilter(pcl::Indices& indices) override;

private:
  void requireInput() const;

  Parameters parameters_;
};

}  // namespace pcl_grasp
