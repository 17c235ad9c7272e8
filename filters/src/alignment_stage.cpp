#include <pcl_grasp/filters/impl/alignment_stage.hpp>
#include <pcl_grasp/filters/principal_axes_alignment.h>
#include <pcl_grasp/filters/upright_alignment.h>

#include <pcl/point_types.h>

#define PCL_GRASP_INSTANTIATE_ALIGNMENT_STAGES(T)                                                 \
  template class pcl_grasp::AlignmentStage<T, pcl_grasp::UprightAlignment<T>>;                    \
  template class pcl_grasp::AlignmentStage<T, pcl_grasp::PrincipalAxesAlignment<T>>;

PCL_GRASP_INSTANTIATE_ALIGNMENT_STAGES(pcl::PointXYZ)
PCL_GRASP_INSTANTIATE_ALIGNMENT_STAGES(pcl::PointXYZRGB)
PCL_GRASP_INSTANTIATE_ALIGNMENT_STAGES(pcl::PointNormal)
