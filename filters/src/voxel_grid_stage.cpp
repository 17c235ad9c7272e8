#include <pcl_grasp/filters/impl/voxel_grid_stage.hpp>

#include <pcl/point_types.h>

template class pcl_grasp::VoxelGridStage<pcl::PointXYZ>;
template class pcl_grasp::VoxelGridStage<pcl::PointXYZRGB>;
template class pcl_grasp::VoxelGridStage<pcl::PointNormal>;
