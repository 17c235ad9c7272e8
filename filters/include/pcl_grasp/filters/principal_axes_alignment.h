#pragma once

#include <pcl/filters/filter.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <memory>

namespace pcl_grasp
{
/** Moves a cloud into its principal frame, for clouds whose up direction is unknown: the centroid
 * goes to the origin and the eigenvectors of the covariance, by decreasing eigenvalue, to X (major),
 * Y (middle) and Z (minor).
 *
 * Sign convention: X and Z point so that the third central moment of the points along them is
 * non-negative (the heavier tail on the positive side; not always the side a person would pick: a
 * knob on a box's top face fills the upper of the two z modes of the surface samples and so skews z
 * negatively), and Y = Z x X, so the frame is right-handed
 * and the transform a proper rigid motion. The result is unique for an object whose covariance has
 * three distinct eigenvalues and which is skewed along its major and minor axes; for symmetric
 * shapes (a bare box) the signs of the symmetric axes are decided by sampling noise.
 *
 * Selected indices, non-finite points, normals and removed indices are handled as in
 * UprightAlignment: only the finite selected points are used and output, in index order. */
template <typename PointT>
class PrincipalAxesAlignment : public pcl::Filter<PointT>
{
public:
  using Ptr = std::shared_ptr<PrincipalAxesAlignment<PointT>>;
  using ConstPtr = std::shared_ptr<const PrincipalAxesAlignment<PointT>>;
  using PointCloud = typename pcl::Filter<PointT>::PointCloud;

  explicit PrincipalAxesAlignment(bool extract_removed_indices = false)
    : pcl::Filter<PointT>(extract_removed_indices)
  {
    this->filter_name_ = "PrincipalAxesAlignment";
  }

  /** pcl::Filter::filter, but a missing input cloud is an InputError rather than PCL's logged
   * no-op (which is what a call through a pcl::Filter pointer still gives). Throws InputError for
   * an empty input or fewer than 3 finite selected points. output may be the input cloud. */
  void filter(PointCloud& output);

  /** Input frame -> principal frame, from the last filter(); identity before. */
  const Eigen::Affine3f& getTransform() const { return transform_; }
  /** Principal frame -> input frame. */
  Eigen::Affine3f getInverseTransform() const { return transform_.inverse(Eigen::Isometry); }
  /** Eigenvalues of the covariance (m^2) along X, Y, Z of the principal frame, decreasing. */
  const Eigen::Vector3f& getEigenvalues() const { return eigenvalues_; }

  using pcl::Filter<PointT>::getClassName;

protected:
  void applyFilter(PointCloud& output) override;

private:
  Eigen::Affine3f transform_ = Eigen::Affine3f::Identity();
  Eigen::Vector3f eigenvalues_ = Eigen::Vector3f::Zero();
};

}  // namespace pcl_grasp
