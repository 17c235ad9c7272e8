#include <pcl_grasp/features/impl/cylinder_handle_estimation.hpp>

#include <pcl/point_types.h>

template class pcl_grasp::CylinderHandleEstimation<pcl::PointXYZ>;
template class pcl_grasp::CylinderHandleEstimation<pcl::PointXYZRGB>;
template class pcl_grasp::CylinderHandleEstimation<pcl::PointNormal>;
