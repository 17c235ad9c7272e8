#include <pcl_grasp/filters/impl/upright_alignment.hpp>

#include <pcl/point_types.h>

template class pcl_grasp::UprightAlignment<pcl::PointXYZ>;
template class pcl_grasp::UprightAlignment<pcl::PointXYZRGB>;
template class pcl_grasp::UprightAlignment<pcl::PointNormal>;
