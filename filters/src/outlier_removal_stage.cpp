#include <pcl_grasp/filters/impl/outlier_removal_stage.hpp>

#include <pcl/point_types.h>

template class pcl_grasp::OutlierRemovalStage<pcl::PointXYZ>;
template class pcl_grasp::OutlierRemovalStage<pcl::PointXYZRGB>;
template class pcl_grasp::OutlierRemovalStage<pcl::PointNormal>;
