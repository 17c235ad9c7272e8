#pragma once

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/filters/impl/pcl_filter_stage.hpp>
#include <pcl_grasp/filters/voxel_neighbour_outlier_removal.h>
#include <pcl_grasp/filters/voxel_neighbour_outlier_removal_stage.h>

namespace pcl_grasp
{
template <typename PointT>
typename pcl::Filter<PointT>::Ptr
VoxelNeighbourOutlierRemovalStage<PointT>::makeFilter(
    const std::string& name, const VoxelNeighbourOutlierRemovalParameters& parameters)
{
  auto filter = std::make_shared<VoxelNeighbourOutlierRemoval<PointT>>();
  try {
    filter->setParameters(parameters);
  }
  catch (const ParameterError& e) {
    throw ParameterError(name + ": " + e.what());
  }
  return filter;
}

template <typename PointT>
VoxelNeighbourOutlierRemovalStage<PointT>::VoxelNeighbourOutlierRemovalStage(
    const std::string& name, const VoxelNeighbourOutlierRemovalParameters& parameters)
  : PclFilterStage<PointT>(name, makeFilter(name, parameters)), parameters_(parameters)
{
}

template <typename PointT>
void
VoxelNeighbourOutlierRemovalStage<PointT>::apply(const typename PointCloud::ConstPtr& input,
                                                 PointCloud& output)
{
  try {
    PclFilterStage<PointT>::apply(input, output);
  }
  catch (const ParameterError& e) {
    throw ParameterError(this->name() + ": " + e.what());
  }
}

template <typename PointT>
void
VoxelNeighbourOutlierRemovalStage<PointT>::checkInput(const PointCloud&,
                                                      const pcl::Indices& finite_indices) const
{
  if (finite_indices.size() < parameters_.min_block_points)
    throw InputError(this->name() + ": needs at least min_block_points = " +
                     std::to_string(parameters_.min_block_points) +
                     " points with finite coordinates, got " +
                     std::to_string(finite_indices.size()));
}

}  // namespace pcl_grasp
