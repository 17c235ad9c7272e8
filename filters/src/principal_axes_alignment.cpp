#include <pcl_grasp/filters/impl/principal_axes_alignment.hpp>

#include <pcl/point_types.h>

template class pcl_grasp::PrincipalAxesAlignment<pcl::PointXYZ>;
template class pcl_grasp::PrincipalAxesAlignment<pcl::PointXYZRGB>;
template class pcl_grasp::PrincipalAxesAlignment<pcl::PointNormal>;
