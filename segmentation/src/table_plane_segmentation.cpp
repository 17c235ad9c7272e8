#include <pcl_grasp/segmentation/impl/table_plane_segmentation.hpp>

#include <pcl/point_types.h>

template class pcl_grasp::TablePlaneSegmentation<pcl::PointXYZ>;
template class pcl_grasp::TablePlaneSegmentation<pcl::PointXYZRGBA>;
