#include <pcl_grasp/pipeline/impl/pipeline.hpp>

#include <pcl/point_types.h>

template class pcl_grasp::Pipeline<pcl::PointXYZ>;
template class pcl_grasp::Pipeline<pcl::PointXYZRGB>;
template class pcl_grasp::Pipeline<pcl::PointNormal>;
