#pragma once

#include <pcl_grasp/core/triangle_mesh.h>

#include <pcl/point_cloud.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace pcl_grasp
{
/** Area-weighted uniform sampling of a triangle mesh's surface into a point cloud.
 *
 * Each point picks a triangle with probability proportional to its area, then a uniform
 * barycentric position inside it. The same mesh, parameters and seed always give the same cloud.
 * Point types with normals (pcl::PointNormal) get the triangle's outward normal.
 *
 * \code
 * pcl_grasp::MeshSampler sampler;
 * sampler.setInputMesh(mesh);
 * sampler.setParameters({10000, 42});
 * pcl::PointCloud<pcl::PointXYZ> cloud;
 * sampler.sample(cloud);
 * \endcode */
class MeshSampler
{
public:
  using Ptr = std::shared_ptr<MeshSampler>;
  using ConstPtr = std::shared_ptr<const MeshSampler>;

  struct Parameters
  {
    std::size_t num_points = 5000;  ///< points to draw; in [1, kMaxPoints]
    std::uint32_t seed = 0;         ///< seed of the random engine (std::mt19937)
  };

  /** Largest num_points accepted (about 1.6 GB of PointXYZ): a count from outside cannot exhaust
   * memory. */
  static constexpr std::size_t kMaxPoints = 100'000'000;

  void setInputMesh(const TriangleMesh::ConstPtr& mesh) { mesh_ = mesh; }
  const TriangleMesh::ConstPtr& getInputMesh() const { return mesh_; }
  void setParameters(const Parameters& parameters) { parameters_ = parameters; }
  const Parameters& getParameters() const { return parameters_; }

  /** Draws the points. Throws InputError for a missing mesh, one without triangles, or one whose
   * total area is zero or not finite; ParameterError for num_points outside [1, kMaxPoints]. */
  template <typename PointT>
  void sample(pcl::PointCloud<PointT>& output);

  /** The triangle each point of the last sample() came from. */
  const std::vector<std::size_t>& getTriangleIndices() const { return triangle_indices_; }

  static const char* getClassName() { return "MeshSampler"; }

private:
  TriangleMesh::ConstPtr mesh_;
  Parameters parameters_;
  std::vector<std::size_t> triangle_indices_;
};

}  // namespace pcl_grasp
