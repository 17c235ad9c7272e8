#include <pcl_grasp/filters/impl/hidden_point_removal.hpp>

#include <pcl/point_types.h>

template class pcl_grasp::HiddenPointRemoval<pcl::PointXYZ>;
template class pcl_grasp::HiddenPointRemoval<pcl::PointXYZRGB>;
