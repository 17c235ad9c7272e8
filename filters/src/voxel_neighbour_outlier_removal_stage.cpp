#include <pcl_grasp/filters/impl/voxel_neighbour_outlier_removal_stage.hpp>

#include <pcl/point_types.h>

template class pcl_grasp::VoxelNeighbourOutlierRemovalStage<pcl::PointXYZ>;
template class pcl_grasp::VoxelNeighbourOutlierRemovalStage<pcl::PointXYZRGB>;
