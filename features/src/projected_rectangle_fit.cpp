#include <pcl_grasp/features/impl/projected_rectangle_fit.hpp>

#include <pcl/point_types.h>

template class pcl_grasp::ProjectedRectangleFit<pcl::PointXYZ>;
template class pcl_grasp::ProjectedRectangleFit<pcl::PointXYZRGB>;
template class pcl_grasp::ProjectedRectangleFit<pcl::PointNormal>;
