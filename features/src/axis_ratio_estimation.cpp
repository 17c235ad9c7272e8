#include <pcl_grasp/features/impl/axis_ratio_estimation.hpp>

#include <pcl/point_types.h>

template class pcl_grasp::AxisRatioEstimation<pcl::PointXYZ>;
template class pcl_grasp::AxisRatioEstimation<pcl::PointXYZRGB>;
template class pcl_grasp::AxisRatioEstimation<pcl::PointNormal>;
