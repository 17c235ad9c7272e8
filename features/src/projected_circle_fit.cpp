#include <pcl_grasp/features/impl/projected_circle_fit.hpp>

#include <pcl/point_types.h>

template class pcl_grasp::ProjectedCircleFit<pcl::PointXYZ>;
template class pcl_grasp::ProjectedCircleFit<pcl::PointXYZRGB>;
template class pcl_grasp::ProjectedCircleFit<pcl::PointNormal>;
