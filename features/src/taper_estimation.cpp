#include <pcl_grasp/features/impl/taper_estimation.hpp>

#include <pcl/point_types.h>

template class pcl_grasp::TaperEstimation<pcl::PointXYZ>;
template class pcl_grasp::TaperEstimation<pcl::PointXYZRGB>;
template class pcl_grasp::TaperEstimation<pcl::PointNormal>;
