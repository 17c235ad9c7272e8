#include <pcl_grasp/filters/impl/pcl_filter_stage.hpp>

#include <pcl/point_types.h>

template class pcl_grasp::PclFilterStage<pcl::PointXYZ>;
template class pcl_grasp::PclFilterStage<pcl::PointXYZRGB>;
template class pcl_grasp::PclFilterStage<pcl::PointNormal>;
