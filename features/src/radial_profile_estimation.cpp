#include <pcl_grasp/features/impl/radial_profile_estimation.hpp>

#include <pcl/point_types.h>

template class pcl_grasp::RadialProfileEstimation<pcl::PointXYZ>;
