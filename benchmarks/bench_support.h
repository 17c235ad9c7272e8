// Inputs and peer runs shared by the benchmark binaries (set up outside the timed loops).
#pragma once

#include <pcl_grasp/filters/mesh_sampler.h>
#include <pcl_grasp/filters/upright_alignment.h>
#include <pcl_grasp/synthetic/household_objects.h>

#include <pcl/features/normal_3d.h>
#include <pcl/features/vfh.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <tuple>

namespace pcl_grasp_bench
{
using Cloud = pcl::PointCloud<pcl::PointXYZ>;

/** A surface sample of the generated object with n points (seeds 7 and 8 are used), as it stands
 * on the table (+Z up, the pipeline's input frame). Cached: setup is not timed. */
inline const Cloud::ConstPtr&
sampledObject(const std::string& kind, std::int64_t n, std::uint32_t seed)
{
  static std::map<std::tuple<std::string, std::int64_t, std::uint32_t>, Cloud::ConstPtr> cache;
  auto& cloud = cache[{kind, n, seed}];
  if (!cloud) {
    pcl_grasp::MeshSampler sampler;
    sampler.setInputMesh(
        std::make_shared<const pcl_grasp::TriangleMesh>(pcl_grasp::synthetic::makeObject(kind)));
    sampler.setParameters({static_cast<std::size_t>(n), seed});
    auto sampled = std::make_shared<Cloud>();
    sampler.sample(*sampled);
    cloud = sampled;
  }
  return cloud;
}

/** sampledObject stood upright with its yaw normalised: the frame the features and the grasp
 * estimators get from the pipeline. Cached. */
inline const Cloud::ConstPtr&
alignedObject(const std::string& kind, std::int64_t n, std::uint32_t seed)
{
  static std::map<std::tuple<std::string, std::int64_t, std::uint32_t>, Cloud::ConstPtr> cache;
  auto& cloud = cache[{kind, n, seed}];
  if (!cloud) {
    pcl_grasp::UprightAlignment<pcl::PointXYZ> align;
    pcl_grasp::UprightAlignmentParameters p;
    p.normalize_yaw = true;
    align.setParameters(p);
    align.setInputCloud(sampledObject(kind, n, seed));
    auto aligned = std::make_shared<Cloud>();
    align.filter(*aligned);
    cloud = aligned;
  }
  return cloud;
}

/** The two inputs a timed loop alternates between (so that no result cached across calls is
 * reused, as CylinderHandleEstimation would for the same points). */
inline std::array<Cloud::ConstPtr, 2>
sampledObjects(const std::string& kind, std::int64_t n)
{
  return {sampledObject(kind, n, 7), sampledObject(kind, n, 8)};
}

inline std::array<Cloud::ConstPtr, 2>
alignedObjects(const std::string& kind, std::int64_t n)
{
  return {alignedObject(kind, n, 7), alignedObject(kind, n, 8)};
}

/** VFH as a PCL user runs it on a bare cloud: pcl::NormalEstimation (kd-tree, radius in the
 * cloud's units) and pcl::VFHEstimation. */
inline void
computeVfhWithNormals(const Cloud::ConstPtr& input, double radius,
                      pcl::PointCloud<pcl::VFHSignature308>& output)
{
  auto tree = std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> normal_estimation;
  normal_estimation.setInputCloud(input);
  normal_estimation.setSearchMethod(tree);
  normal_estimation.setRadiusSearch(radius);
  auto normals = std::make_shared<pcl::PointCloud<pcl::Normal>>();
  normal_estimation.compute(*normals);
  pcl::VFHEstimation<pcl::PointXYZ, pcl::Normal, pcl::VFHSignature308> vfh;
  vfh.setInputCloud(input);
  vfh.setInputNormals(normals);
  vfh.setSearchMethod(tree);
  vfh.compute(output);
}

}  // namespace pcl_grasp_bench
