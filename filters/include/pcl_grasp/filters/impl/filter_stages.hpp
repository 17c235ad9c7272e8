#pragma once

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/filters/filter_stages.h>
#include <pcl_grasp/filters/impl/alignment_stage.hpp>
#include <pcl_grasp/filters/impl/outlier_removal_stage.hpp>
#include <pcl_grasp/filters/impl/pcl_filter_stage.hpp>
#include <pcl_grasp/filters/impl/voxel_grid_stage.hpp>
#include <pcl_grasp/filters/impl/voxel_neighbour_outlier_removal_stage.hpp>

#include <pcl/filters/crop_box.h>

#include <cmath>
#include <memory>
#include <sstream>

namespace pcl_grasp
{
template <typename PointT>
typename FilterStage<PointT>::Ptr
makeCropBoxStage(const CropBoxParameters& parameters, const std::string& name)
{
  const char* axes = "xyz";
  for (int axis = 0; axis < 3; ++axis) {
    const float lo = parameters.min_m[axis], hi = parameters.max_m[axis];
    if (std::isnan(lo) || std::isnan(hi)) {
      std::ostringstream message;
      message << name << ": min_m." << axes[axis] << " and max_m." << axes[axis]
              << " must not be NaN, got " << lo << " and " << hi;
      throw ParameterError(message.str());
    }
    if (lo > hi) {
      std::ostringstream message;
      message << name << ": min_m." << axes[axis] << " = " << lo << " is greater than max_m."
              << axes[axis] << " = " << hi;
      throw ParameterError(message.str());
    }
  }
  auto filter = std::make_shared<pcl::CropBox<PointT>>();
  filter->setMin(parameters.min_m.homogeneous());
  filter->setMax(parameters.max_m.homogeneous());
  filter->setNegative(parameters.negative);
  return std::make_shared<PclFilterStage<PointT>>(name, filter);
}

template <typename PointT>
typename FilterStage<PointT>::Ptr
makeVoxelGridStage(const VoxelGridParameters& parameters, const std::string& name)
{
  return std::make_shared<VoxelGridStage<PointT>>(name, parameters);
}

template <typename PointT>
typename FilterStage<PointT>::Ptr
makeOutlierRemovalStage(const OutlierRemovalParameters& parameters, const std::string& name)
{
  return std::make_shared<OutlierRemovalStage<PointT>>(name, parameters);
}

template <typename PointT>
typename FilterStage<PointT>::Ptr
makeVoxelNeighbourOutlierRemovalStage(const VoxelNeighbourOutlierRemovalParameters& parameters,
                                      const std::string& name)
{
  return std::make_shared<VoxelNeighbourOutlierRemovalStage<PointT>>(name, parameters);
}

template <typename PointT>
typename FilterStage<PointT>::Ptr
makeUprightAlignmentStage(const UprightAlignmentParameters& parameters, const std::string& name)
{
  auto alignment = std::make_shared<UprightAlignment<PointT>>();
  try {
    alignment->setParameters(parameters);
  }
  catch (const ParameterError& e) {
    throw ParameterError(name + ": " + e.what());
  }
  return std::make_shared<AlignmentStage<PointT, UprightAlignment<PointT>>>(name, alignment);
}

template <typename PointT>
typename FilterStage<PointT>::Ptr
makePrincipalAxesAlignmentStage(const std::string& name)
{
  return std::make_shared<AlignmentStage<PointT, PrincipalAxesAlignment<PointT>>>(
      name, std::make_shared<PrincipalAxesAlignment<PointT>>());
}

}  // namespace pcl_grasp
