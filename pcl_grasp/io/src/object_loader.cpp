#include <pcl_grasp/io/impl/object_loader.hpp>

#include <pcl/point_types.h>

#define PCL_GRASP_INSTANTIATE_LOAD_OBJECT(T)                                                       \
  template pcl::PointCloud<T>::Ptr pcl_grasp::io::loadObject<T>(                                   \
      const std::string&, const pcl_grasp::io::LoadOptions&, pcl_grasp::io::LoadReport*);      \
  template pcl::PointCloud<T>::Ptr pcl_grasp::io::loadObjectFromBuffer<T>(                         \
      std::string_view, pcl_grasp::io::FileFormat, const std::string&,                             \
      const pcl_grasp::io::LoadOptions&, pcl_grasp::io::LoadReport*);

PCL_GRASP_INSTANTIATE_LOAD_OBJECT(pcl::PointXYZ)
PCL_GRASP_INSTANTIATE_LOAD_OBJECT(pcl::PointXYZRGB)
PCL_GRASP_INSTANTIATE_LOAD_OBJECT(pcl::PointNormal)
