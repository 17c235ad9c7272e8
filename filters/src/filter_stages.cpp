#include <pcl_grasp/filters/impl/filter_stages.hpp>

#include <pcl/point_types.h>

#define PCL_GRASP_INSTANTIATE_FILTER_STAGE_FACTORIES(T)                                           \
  template pcl_grasp::FilterStage<T>::Ptr pcl_grasp::makeCropBoxStage<T>(                         \
      const pcl_grasp::CropBoxParameters&, const std::string&);                                              \
  template pcl_grasp::FilterStage<T>::Ptr pcl_grasp::makeVoxelGridStage<T>(                       \
      const pcl_grasp::VoxelGridParameters&, const std::string&);                                            \
  template pcl_grasp::FilterStage<T>::Ptr pcl_grasp::makeOutlierRemovalStage<T>(                  \
      const pcl_grasp::OutlierRemovalParameters&, const std::string&);                                       \
  template pcl_grasp::FilterStage<T>::Ptr pcl_grasp::makeUprightAlignmentStage<T>(                \
      const pcl_grasp::UprightAlignmentParameters&, const std::string&);                                     \
  template pcl_grasp::FilterStage<T>::Ptr pcl_grasp::makePrincipalAxesAlignmentStage<T>(          \
      const std::string&);

PCL_GRASP_INSTANTIATE_FILTER_STAGE_FACTORIES(pcl::PointXYZ)
PCL_GRASP_INSTANTIATE_FILTER_STAGE_FACTORIES(pcl::PointXYZRGB)
PCL_GRASP_INSTANTIATE_FILTER_STAGE_FACTORIES(pcl::PointNormal)

template pcl_grasp::FilterStage<pcl::PointXYZ>::Ptr
pcl_grasp::makeVoxelNeighbourOutlierRemovalStage<pcl::PointXYZ>(
    const pcl_grasp::VoxelNeighbourOutlierRemovalParameters&, const std::string&);
template pcl_grasp::FilterStage<pcl::PointXYZRGB>::Ptr
pcl_grasp::makeVoxelNeighbourOutlierRemovalStage<pcl::PointXYZRGB>(
    const pcl_grasp::VoxelNeighbourOutlierRemovalParameters&, const std::string&);
