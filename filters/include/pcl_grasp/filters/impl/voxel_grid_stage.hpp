#pragma once

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/filters/impl/pcl_filter_stage.hpp>
#include <pcl_grasp/filters/voxel_grid_stage.h>

#include <pcl/common/common.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <type_traits>

namespace pcl_grasp
{
template <typename PointT>
typename pcl::Filter<PointT>::Ptr
VoxelGridStage<PointT>::makeFilter(const std::string& name, const VoxelGridParameters& parameters)
{
  if (!(parameters.leaf_size_m > 0.f) || !std::isfinite(parameters.leaf_size_m)) {
    std::ostringstream message;
    message << name << ": leaf_size_m must be finite and > 0, got " << parameters.leaf_size_m;
    throw ParameterError(message.str());
  }
  if (parameters.min_points_per_voxel < 1)
    throw ParameterError(name + ": min_points_per_voxel must be >= 1, got 0");
  auto filter = std::make_shared<pcl::VoxelGrid<PointT>>();
  const float leaf = parameters.leaf_size_m;
  filter->setLeafSize(leaf, leaf, leaf);
  filter->setMinimumPointsNumberPerVoxel(parameters.min_points_per_voxel);
  // A PointXYZ has no field but x, y and z: PCL's centroid of the coordinates alone is then the
  // same sums and the same quotient as its centroid of all fields, without the per-field
  // accumulator (about 5% of the filter's time).
  if constexpr (std::is_same_v<PointT, pcl::PointXYZ>)
    filter->setDownsampleAllData(false);
  return filter;
}

template <typename PointT>
VoxelGridStage<PointT>::VoxelGridStage(const std::string& name,
                                       const VoxelGridParameters& parameters)
  : PclFilterStage<PointT>(name, makeFilter(name, parameters)), parameters_(parameters)
{
}

template <typename PointT>
void
VoxelGridStage<PointT>::checkInput(const PointCloud& input,
                                   const pcl::Indices& finite_indices) const
{
  Eigen::Vector4f lo, hi;
  pcl::getMinMax3D(input, finite_indices, lo, hi);
  // The same float arithmetic as pcl::VoxelGrid::applyFilter: both its own overflow test and the
  // voxel numbers it then computes must fit in an int32.
  const float inverse_leaf = 1.f / parameters_.leaf_size_m;
  const double int_max = static_cast<double>(std::numeric_limits<std::int32_t>::max());
  double pcl_count = 1.0, voxel_count = 1.0;
  bool fits = true;
  for (int axis = 0; axis < 3; ++axis) {
    pcl_count *= std::floor(static_cast<double>((hi[axis] - lo[axis]) * inverse_leaf)) + 1.0;
    const double first = std::floor(static_cast<double>(lo[axis] * inverse_leaf));
    const double last = std::floor(static_cast<double>(hi[axis] * inverse_leaf));
    fits = fits && std::abs(first) <= int_max && std::abs(last) <= int_max;
    voxel_count *= last - first + 1.0;
  }
  if (!fits || !(pcl_count <= int_max) || !(voxel_count <= int_max)) {
    std::ostringstream message;
    message << this->name() << ": leaf_size_m = " << parameters_.leaf_size_m
            << " is too small for the input's extent of " << hi[0] - lo[0] << " x " << hi[1] - lo[1]
            << " x " << hi[2] - lo[2] << " m at distance up to "
            << std::max(lo.head<3>().cwiseAbs().maxCoeff(), hi.head<3>().cwiseAbs().maxCoeff())
            << " m: the grid would need more voxels than PCL's 32-bit voxel index allows";
    throw ParameterError(message.str());
  }
}

}  // namespace pcl_grasp
