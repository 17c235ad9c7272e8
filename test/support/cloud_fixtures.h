#pragma once

// Clouds the feature tests share: surface samples of generated meshes, and the same cloud at half
// the density (the invariance the features promise).

#include <pcl_grasp/core/triangle_mesh.h>
#include <pcl_grasp/filters/filter_stages.h>
#include <pcl_grasp/filters/mesh_sampler.h>

#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>

namespace pcl_grasp_test
{
using XYZCloud = pcl::PointCloud<pcl::PointXYZ>;

/** n area-weighted surface points of the mesh, seeded. */
inline XYZCloud::Ptr
sample(const pcl_grasp::TriangleMesh& mesh, std::size_t n = 5000, std::uint32_t seed = 1)
{
  pcl_grasp::MeshSampler sampler;
  sampler.setInputMesh(std::make_shared<pcl_grasp::TriangleMesh>(mesh));
  sampler.setParameters({n, seed});
  auto cloud = std::make_shared<XYZCloud>();
  sampler.sample(*cloud);
  return cloud;
}

/** The cloud through a voxel grid whose leaf keeps between 45% and 55% of the points, found by
 * bisection on the leaf size. */
inline XYZCloud::Ptr
halfDensity(const XYZCloud::ConstPtr& cloud)
{
  double lo = 1e-4, hi = 0.05;
  auto output = std::make_shared<XYZCloud>();
  for (int i = 0; i < 40; ++i) {
    const double leaf = std::sqrt(lo * hi);
    pcl_grasp::makeVoxelGridStage<pcl::PointXYZ>({static_cast<float>(leaf), 1})
        ->apply(cloud, *output);
    const double kept = static_cast<double>(output->size()) / static_cast<double>(cloud->size());
    if (kept > 0.55)
      lo = leaf;
    else if (kept < 0.45)
      hi = leaf;
    else
      return output;
  }
  ADD_FAILURE() << "no leaf size halves the density";
  return output;
}

}  // namespace pcl_grasp_test
