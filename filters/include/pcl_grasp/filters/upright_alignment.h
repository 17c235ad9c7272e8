#pragma once

#include <pcl_grasp/filters/impl/alignment_utils.hpp>

#include <pcl/filters/filter.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <memory>
#include <vector>

namespace pcl_grasp
{
/** Parameters of UprightAlignment. Outside the class template so that a configuration reader can
 * fill them without choosing a point type. */
struct UprightAlignmentParameters
{
  /** What "centred on the Z axis" means. */
  enum class Centre
  {
    bounding_box,  ///< the XY centre of the axis-aligned bounding box, robust to the uneven
                   ///< density of a partial view
    centroid       ///< the XY mean of the points
  };

  /** The object's up direction in the input frame (e.g. the table normal); any finite non-zero
   * length, it is normalised. */
  Eigen::Vector3f up = Eigen::Vector3f::UnitZ();
  /** Also turn the object about Z so that its principal horizontal axis lies along +X. */
  bool normalize_yaw = false;
  Centre centre = Centre::bounding_box;
};

/** Stands an object upright: rotates `up` onto +Z, puts the object's base (its minimum z after the
 * rotation) on z = 0 and its centre (see Parameters::centre) on the Z axis.
 *
 * The rotation is the minimal one taking `up` to +Z (Eigen::Quaternion::FromTwoVectors); for
 * up = -Z it is 180 degrees about X. With normalize_yaw, the object is then turned about Z so that
 * the largest eigenvector of the 2x2 XY covariance lies along X, its sign chosen so that the third
 * central moment along X is non-negative (the longer tail, e.g. a mug's handle, on +X). The same
 * object under any yaw then comes out the same, except for shapes whose XY covariance is isotropic
 * or whose X skew is zero (a bare cylinder, a box), where the yaw stays arbitrary.
 *
 * Only the points selected by setIndices are used and output, in index order. Points with a
 * non-finite x, y or z are ignored and left out of the output (so is_dense is true and the output is
 * unorganised, height 1); they are the removed indices when extract_removed_indices is set. Normals
 * (pcl::PointNormal) are rotated with the points. As in every pcl::Filter, the output's
 * sensor_origin_ and header are the input's, unchanged.
 *
 * \code
 * pcl_grasp::UprightAlignment<pcl::PointXYZ> align;
 * align.setParameters({table_normal, true});
 * align.setInputCloud(cloud);
 * align.filter(aligned);
 * const Eigen::Affine3f to_input = align.getInverseTransform();
 * \endcode */
template <typename PointT>
class UprightAlignment : public pcl::Filter<PointT>
{
public:
  using Ptr = std::shared_ptr<UprightAlignment<PointT>>;
  using ConstPtr = std::shared_ptr<const UprightAlignment<PointT>>;
  using PointCloud = typename pcl::Filter<PointT>::PointCloud;
  using Parameters = UprightAlignmentParameters;

  explicit UprightAlignment(bool extract_removed_indices = false)
    : pcl::Filter<PointT>(extract_removed_indices)
  {
    this->filter_name_ = "UprightAlignment";
  }

  /** Throws ParameterError for a zero or non-finite up vector. */
  void setParameters(const Parameters& parameters);
  const Parameters& getParameters() const { return parameters_; }

  /** pcl::Filter::filter, but a missing input cloud is an InputError rather than PCL's logged
   * no-op (which is what a call through a pcl::Filter pointer still gives). Throws InputError for
   * an empty input or fewer than 3 finite selected points. output may be the input cloud. */
  void filter(PointCloud& output);

  /** Input frame -> aligned frame, from the last filter(); identity before. */
  const Eigen::Affine3f& getTransform() const { return transform_; }
  /** Aligned frame -> input frame. */
  Eigen::Affine3f getInverseTransform() const { return transform_.inverse(Eigen::Isometry); }

  using pcl::Filter<PointT>::getClassName;

protected:
  void applyFilter(PointCloud& output) override;

private:
  static Eigen::Matrix3d rotationUpToZ(const Eigen::Vector3d& up);
  static Eigen::Matrix3d yawToPrincipalAxis(const std::vector<Eigen::Vector3d>& points);

  Parameters parameters_;
  Eigen::Affine3f transform_ = Eigen::Affine3f::Identity();
  // Scratch kept between calls: an aligner reused for a stream of clouds allocates nothing here.
  detail::FinitePoints finite_;
  std::vector<Eigen::Vector3d> upright_;
};

}  // namespace pcl_grasp
