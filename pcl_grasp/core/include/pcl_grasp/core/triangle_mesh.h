#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <pcl/PolygonMesh.h>

#include <cstddef>
#include <memory>
#include <vector>

namespace pcl_grasp
{
/** An indexed triangle mesh in metres (or file units before scaling).
 *
 * Kept deliberately simpler than pcl::PolygonMesh (which stores vertices as a PCLPointCloud2 blob):
 * the samplers, the scanner and the generator work on plain vertex and index arrays. Conversions to
 * and from pcl::PolygonMesh are provided for users who hold one. Triangles are wound
 * counter-clockwise seen from outside, so that the right-hand normal points out. */
struct TriangleMesh
{
  using Ptr = std::shared_ptr<TriangleMesh>;
  using ConstPtr = std::shared_ptr<const TriangleMesh>;

  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> triangles;

  bool empty() const { return triangles.empty(); }
  std::size_t size() const { return triangles.size(); }

  /** Twice-area-free cross product of triangle i (length = 2 * area, direction = outward normal). */
  Eigen::Vector3f triangleCross(std::size_t i) const;
  float triangleArea(std::size_t i) const { return 0.5f * triangleCross(i).norm(); }
  /** Unit outward normal of triangle i, or zero for a degenerate triangle. */
  Eigen::Vector3f triangleNormal(std::size_t i) const;
  double surfaceArea() const;

  /** Axis-aligned bounds of the vertices; min > max for an empty mesh. */
  void getBounds(Eigen::Vector3f& min_pt, Eigen::Vector3f& max_pt) const;

  /** Applies p -> transform * p to every vertex (flips winding if the transform mirrors). */
  void transform(const Eigen::Affine3f& transform);

  /** Appends another mesh (its indices are offset). */
  void append(const TriangleMesh& other);
};

/** Converts to PCL's mesh type (vertices as a PointXYZ cloud blob). */
pcl::PolygonMesh toPolygonMesh(const TriangleMesh& mesh);

/** Converts from PCL's mesh type; polygons with more than three vertices are fan-triangulated.
 * Throws InputError if the cloud has no x, y, z fields or a polygon indexes past the vertices. */
TriangleMesh fromPolygonMesh(const pcl::PolygonMesh& mesh);

}  // namespace pcl_grasp
