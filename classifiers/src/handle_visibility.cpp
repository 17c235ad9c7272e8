#include <pcl_grasp/classifiers/handle_visibility.h>

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/features/cylinder_handle_estimation.h>
#include <pcl_grasp/filters/mesh_sampler.h>

#include <pcl/kdtree/kdtree_flann.h>

#include <memory>

namespace pcl_grasp
{
std::vector<bool>
handleVisibleInViews(const TriangleMesh& upright_mesh,
                     const std::vector<pcl::PointCloud<pcl::PointXYZ>>& views,
                     const std::vector<ViewPose>& poses,
                     const HandleVisibilityParameters& parameters)
{
  if (views.size() != poses.size())
    throw InputError("handleVisibleInViews: " + std::to_string(views.size()) + " views but " +
                     std::to_string(poses.size()) + " poses");
  if (parameters.sample_points < 1000 || !(parameters.near_m > 0.0) ||
      !(parameters.min_seen_fraction > 0.0 && parameters.min_seen_fraction <= 1.0))
    throw ParameterError("handleVisibleInViews: sample_points must be >= 1000, near_m > 0 and "
                         "min_seen_fraction in (0, 1]");
  std::vector<bool> visible(views.size(), true);

  using Cloud = pcl::PointCloud<pcl::PointXYZ>;
  MeshSampler sampler;
  sampler.setInputMesh(std::make_shared<const TriangleMesh>(upright_mesh));
  sampler.setParameters({parameters.sample_points, 1});
  Cloud::Ptr sample(new Cloud);
  sampler.sample(*sample);
  CylinderHandleEstimation<pcl::PointXYZ> handle;
  handle.setInputCloud(sample);
  pcl::PointCloud<pcl::Histogram<1>> value;
  handle.compute(value);
  const pcl::Indices& handle_indices = handle.getHandleIndices();
  if (handle_indices.size() < parameters.min_handle_points)
    return visible;

  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  pcl::Indices found;
  std::vector<float> distances;
  const float radius = static_cast<float>(parameters.near_m);
  for (std::size_t v = 0; v < views.size(); ++v) {
    if (views[v].empty()) {
      visible[v] = false;
      continue;
    }
    tree.setInputCloud(std::make_shared<const Cloud>(views[v]));
    std::size_t seen = 0;
    for (const auto index : handle_indices) {
      pcl::PointXYZ p;
      p.getVector3fMap() = poses[v].mesh_to_view * (*sample)[index].getVector3fMap();
      seen += tree.radiusSearch(p, radius, found, distances, 1) > 0;
    }
    visible[v] = static_cast<double>(seen) >=
                 parameters.min_seen_fraction * static_cast<double>(handle_indices.size());
  }
  return visible;
}

}  // namespace pcl_grasp
