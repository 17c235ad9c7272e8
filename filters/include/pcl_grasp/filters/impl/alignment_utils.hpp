#pragma once

// Steps shared by UprightAlignment and PrincipalAxesAlignment; not part of the public API.

#include <pcl_grasp/core/errors.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/types.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace pcl_grasp
{
namespace detail
{
/** The finite points among input[indices], in index order, in double precision. */
struct FinitePoints
{
  std::vector<Eigen::Vector3d> points;
  pcl::Indices indices;      ///< input index of each entry of points
  pcl::Indices non_finite;  ///< selected input indices skipped for a non-finite x, y or z
};

/** collectFinitePoints into result, whose buffers are reused (an aligner kept between calls then
 * allocates nothing for them). */
template <typename PointT>
void
collectFinitePoints(const pcl::PointCloud<PointT>& input, const pcl::Indices& indices,
                    const std::string& who, FinitePoints& result)
{
  if (input.empty())
    throw InputError(who + ": the input cloud is empty");
  if (indices.empty())
    throw InputError(who + ": the indices select no points");
  result.points.clear();
  result.indices.clear();
  result.non_finite.clear();
  result.points.reserve(indices.size());
  result.indices.reserve(indices.size());
  for (const auto index : indices) {
    const PointT& p = input[index];
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) {
      result.points.emplace_back(p.x, p.y, p.z);
      result.indices.push_back(index);
    }
    else {
      result.non_finite.push_back(index);
    }
  }
  if (result.points.size() < 3)
    throw InputError(who + ": needs at least 3 points with finite coordinates, got " +
                     std::to_string(result.points.size()));
}

template <typename PointT>
FinitePoints
collectFinitePoints(const pcl::PointCloud<PointT>& input, const pcl::Indices& indices,
                    const std::string& who)
{
  FinitePoints result;
  collectFinitePoints(input, indices, who, result);
  return result;
}

/** Writes output[i] = input[indices[i]] with xyz = aligned[i] (and normals rotated). The aligned
 * coordinates are given rather than recomputed so that the values the shift was derived from (the
 * minimum z, for one) are exactly the ones written. */
template <typename PointT>
void
writeAlignedPoints(const pcl::PointCloud<PointT>& input, const pcl::Indices& indices,
                   const std::vector<Eigen::Vector3d>& aligned, const Eigen::Matrix3d& rotation,
                   pcl::PointCloud<PointT>& output)
{
  // output may be a temporary while input_ is the caller's cloud; never alias them here.
  pcl::PointCloud<PointT> result;
  result.header = output.header;
  result.sensor_origin_ = output.sensor_origin_;
  result.sensor_orientation_ = output.sensor_orientation_;
  result.resize(indices.size());
  const Eigen::Matrix3f rotation_f = rotation.cast<float>();
  for (std::size_t i = 0; i < indices.size(); ++i) {
    PointT p = input[indices[i]];
    p.x = static_cast<float>(aligned[i].x());
    p.y = static_cast<float>(aligned[i].y());
    p.z = static_cast<float>(aligned[i].z());
    if constexpr (pcl::traits::has_normal_v<PointT>) {
      const Eigen::Vector3f n = rotation_f * Eigen::Vector3f(p.normal_x, p.normal_y, p.normal_z);
      p.normal_x = n.x();
      p.normal_y = n.y();
      p.normal_z = n.z();
    }
    result[i] = p;
  }
  result.width = static_cast<std::uint32_t>(indices.size());
  result.height = 1;
  result.is_dense = true;
  output = std::move(result);
}

/** p -> rotation * p - shift as a float transform. */
inline Eigen::Affine3f
makeTransform(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& shift)
{
  Eigen::Affine3d transform = Eigen::Affine3d::Identity();
  transform.linear() = rotation;
  transform.translation() = -shift;
  return transform.cast<float>();
}

}  // namespace detail
}  // namespace pcl_grasp
