#include <pcl_grasp/features/impl/hough_handle_estimation.hpp>

#include <pcl/point_types.h>

template class pcl_grasp::HoughHandleEstimation<pcl::PointXYZ>;
template class pcl_grasp::HoughHandleEstimation<pcl::PointXYZRGB>;
template class pcl_grasp::HoughHandleEstimation<pcl::PointNormal>;
