#pragma once

// Factories of the filter stages a pipeline configuration names. Each takes a plain parameter
// struct and the stage's name (used in every error message) and validates the parameters, throwing
// ParameterError that names the stage and the parameter. Every stage drops points with non-finite
// coordinates; see each stage class for the rest.

#include <pcl_grasp/filters/alignment_stage.h>
#include <pcl_grasp/filters/filter_stage.h>
#include <pcl_grasp/filters/outlier_removal_stage.h>
#include <pcl_grasp/filters/pcl_filter_stage.h>
#include <pcl_grasp/filters/principal_axes_alignment.h>
#include <pcl_grasp/filters/upright_alignment.h>
#include <pcl_grasp/filters/voxel_grid_stage.h>
#include <pcl_grasp/filters/voxel_neighbour_outlier_removal_stage.h>

#include <Eigen/Core>

#include <string>

namespace pcl_grasp
{
struct CropBoxParameters
{
  /** Corners of the axis-aligned box (m), bounds inclusive; no NaN, min_m <= max_m on every axis.
   * An infinite bound leaves that side open. The defaults are pcl::CropBox's. */
  Eigen::Vector3f min_m = Eigen::Vector3f::Constant(-1.f);
  Eigen::Vector3f max_m = Eigen::Vector3f::Constant(1.f);
  bool negative = false;  ///< keep the points outside the box instead
};

/** pcl::CropBox. */
template <typename PointT>
typename FilterStage<PointT>::Ptr
makeCropBoxStage(const CropBoxParameters& parameters, const std::string& name = "crop_box");

/** pcl::VoxelGrid, see VoxelGridStage. */
template <typename PointT>
typename FilterStage<PointT>::Ptr
makeVoxelGridStage(const VoxelGridParameters& parameters, const std::string& name = "voxel_grid");

/** pcl::StatisticalOutlierRemoval, see OutlierRemovalStage. */
template <typename PointT>
typename FilterStage<PointT>::Ptr
makeOutlierRemovalStage(const OutlierRemovalParameters& parameters,
                        const std::string& name = "outlier_removal");

/** VoxelNeighbourOutlierRemoval, see VoxelNeighbourOutlierRemovalStage; for pcl::PointXYZ and
 * pcl::PointXYZRGB only. */
template <typename PointT>
typename FilterStage<PointT>::Ptr
makeVoxelNeighbourOutlierRemovalStage(
    const VoxelNeighbourOutlierRemovalParameters& parameters,
    const std::string& name = "voxel_neighbour_outlier_removal");

/** UprightAlignment; the stage's transform() is the alignment's. */
template <typename PointT>
typename FilterStage<PointT>::Ptr
makeUprightAlignmentStage(const UprightAlignmentParameters& parameters,
                          const std::string& name = "upright_alignment");

/** PrincipalAxesAlignment; the stage's transform() is the alignment's. */
template <typename PointT>
typename FilterStage<PointT>::Ptr
makePrincipalAxesAlignmentStage(const std::string& name = "principal_axes_alignment");

}  // namespace pcl_grasp
