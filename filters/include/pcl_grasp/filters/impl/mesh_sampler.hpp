#pragma once

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/filters/mesh_sampler.h>

#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

namespace pcl_grasp
{
template <typename PointT>
void
MeshSampler::sample(pcl::PointCloud<PointT>& output)
{
  const std::string who = getClassName();
  if (!mesh_)
    throw InputError(who + ": no input mesh set");
  if (mesh_->triangles.empty())
    throw InputError(who + ": the mesh has no triangles");
  if (parameters_.num_points == 0 || parameters_.num_points > kMaxPoints)
    throw ParameterError(who + ": num_points must be in [1, " + std::to_string(kMaxPoints) +
                         "], got " + std::to_string(parameters_.num_points));

  const std::size_t n_tri = mesh_->triangles.size();
  std::vector<double> cumulative_area(n_tri);
  double total = 0.0;
  for (std::size_t i = 0; i < n_tri; ++i) {
    total += mesh_->triangleArea(i);
    cumulative_area[i] = total;
  }
  if (!(total > 0.0) || !std::isfinite(total))
    throw InputError(who + ": the mesh's surface area is zero or not finite");

  // One engine and explicit uniform draws (not std::discrete_distribution, whose algorithm is
  // implementation-defined) keep the sample identical across standard libraries for a seed.
  std::mt19937 engine(parameters_.seed);
  auto uniform01 = [&engine]() {
    return static_cast<double>(engine() >> 5) * (1.0 / static_cast<double>(1u << 27));
  };

  output.clear();
  output.reserve(parameters_.num_points);
  triangle_indices_.clear();
  triangle_indices_.reserve(parameters_.num_points);
  for (std::size_t k = 0; k < parameters_.num_points; ++k) {
    const double pick = uniform01() * total;
    std::size_t tri = static_cast<std::size_t>(
        std::upper_bound(cumulative_area.begin(), cumulative_area.end(), pick) -
        cumulative_area.begin());
    tri = std::min(tri, n_tri - 1);
    // Uniform barycentric coordinates by the square-root rule (Osada et al. 2002).
    const double s = std::sqrt(uniform01());
    const double t = uniform01();
    const auto& idx = mesh_->triangles[tri];
    const Eigen::Vector3d a = mesh_->vertices[idx[0]].cast<double>();
    const Eigen::Vector3d b = mesh_->vertices[idx[1]].cast<double>();
    const Eigen::Vector3d c = mesh_->vertices[idx[2]].cast<double>();
    const Eigen::Vector3d p = (1.0 - s) * a + s * (1.0 - t) * b + s * t * c;

    PointT point;
    point.x = static_cast<float>(p.x());
    point.y = static_cast<float>(p.y());
    point.z = static_cast<float>(p.z());
    if constexpr (pcl::traits::has_normal_v<PointT>) {
      const Eigen::Vector3f n = mesh_->triangleNormal(tri);
      point.normal_x = n.x();
      point.normal_y = n.y();
      point.normal_z = n.z();
    }
    output.push_back(point);
    triangle_indices_.push_back(tri);
  }
  output.width = static_cast<std::uint32_t>(output.size());
  output.height = 1;
  output.is_dense = true;
}

}  // namespace pcl_grasp
