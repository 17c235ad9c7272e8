#include <pcl_grasp/filters/impl/mesh_sampler.hpp>

#include <pcl/point_types.h>

template void pcl_grasp::MeshSampler::sample<pcl::PointXYZ>(pcl::PointCloud<pcl::PointXYZ>&);
template void pcl_grasp::MeshSampler::sample<pcl::PointXYZRGB>(pcl::PointCloud<pcl::PointXYZRGB>&);
template void pcl_grasp::MeshSampler::sample<pcl::PointNormal>(pcl::PointCloud<pcl::PointNormal>&);
