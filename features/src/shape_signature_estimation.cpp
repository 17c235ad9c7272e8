#include <pcl_grasp/features/impl/shape_signature_estimation.hpp>

#include <pcl/point_types.h>

template class pcl_grasp::ShapeSignatureEstimation<pcl::PointXYZ>;
template class pcl_grasp::ShapeSignatureEstimation<pcl::PointXYZRGB>;
template class pcl_grasp::ShapeSignatureEstimation<pcl::PointNormal>;
