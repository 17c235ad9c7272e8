#include <pcl_grasp/filters/impl/voxel_neighbour_outlier_removal.hpp>

#include <pcl/point_types.h>

template class pcl_grasp::VoxelNeighbourOutlierRemoval<pcl::PointXYZ>;
template class pcl_grasp::VoxelNeighbourOutlierRemoval<pcl::PointXYZRGB>;
