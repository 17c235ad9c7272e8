#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/core/triangle_mesh.h>

#include <pcl/conversions.h>
#include <pcl/point_types.h>

#include <cmath>
#include <limits>
#include <string>

namespace pcl_grasp
{
Eigen::Vector3f
TriangleMesh::triangleCross(std::size_t i) const
{
  const Eigen::Vector3i& t = triangles[i];
  const Eigen::Vector3f& a = vertices[t[0]];
  return (vertices[t[1]] - a).cross(vertices[t[2]] - a);
}

Eigen::Vector3f
TriangleMesh::triangleNormal(std::size_t i) const
{
  // In double: for a tiny triangle the float cross product is denormal, and its norm is then too
  // coarse to give a unit vector (found by fuzz_stl_reader); for a huge one it overflows.
  const Eigen::Vector3i& t = triangles[i];
  const Eigen::Vector3d a = vertices[t[0]].cast<double>();
  const Eigen::Vector3d c =
      (vertices[t[1]].cast<double>() - a).cross(vertices[t[2]].cast<double>() - a);
  const double n = c.norm();
  return n > 0.0 && std::isfinite(n) ? Eigen::Vector3f((c / n).cast<float>())
                                     : Eigen::Vector3f::Zero();
}

double
TriangleMesh::surfaceArea() const
{
  double area = 0.0;
  for (std::size_t i = 0; i < triangles.size(); ++i)
    area += triangleArea(i);
  return area;
}

void
TriangleMesh::getBounds(Eigen::Vector3f& min_pt, Eigen::Vector3f& max_pt) const
{
  min_pt.setConstant(std::numeric_limits<float>::max());
  max_pt.setConstant(std::numeric_limits<float>::lowest());
  for (const auto& v : vertices) {
    min_pt = min_pt.cwiseMin(v);
    max_pt = max_pt.cwiseMax(v);
  }
}

void
TriangleMesh::transform(const Eigen::Affine3f& transform)
{
  for (auto& v : vertices)
    v = transform * v;
  if (transform.linear().determinant() < 0.f)
    for (auto& t : triangles)
      std::swap(t[1], t[2]);
}

void
TriangleMesh::append(const TriangleMesh& other)
{
  const int offset = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  triangles.reserve(triangles.size() + other.triangles.size());
  for (const auto& t : other.triangles)
    triangles.emplace_back(t + Eigen::Vector3i::Constant(offset));
}

pcl::PolygonMesh
toPolygonMesh(const TriangleMesh& mesh)
{
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices)
    cloud.emplace_back(v.x(), v.y(), v.z());
  pcl::PolygonMesh out;
  pcl::toPCLPointCloud2(cloud, out.cloud);
  out.polygons.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    pcl::Vertices poly;
    poly.vertices = {static_cast<pcl::index_t>(t[0]), static_cast<pcl::index_t>(t[1]),
                     static_cast<pcl::index_t>(t[2])};
    out.polygons.push_back(std::move(poly));
  }
  return out;
}

TriangleMesh
fromPolygonMesh(const pcl::PolygonMesh& mesh)
{
  bool has_x = false, has_y = false, has_z = false;
  for (const auto& f : mesh.cloud.fields) {
    has_x |= f.name == "x";
    has_y |= f.name == "y";
    has_z |= f.name == "z";
  }
  if (!(has_x && has_y && has_z))
    throw InputError("fromPolygonMesh: the vertex cloud has no x, y, z fields");
  pcl::PointCloud<pcl::PointXYZ> cloud;
  pcl::fromPCLPointCloud2(mesh.cloud, cloud);
  TriangleMesh out;
  out.vertices.reserve(cloud.size());
  for (const auto& p : cloud)
    out.vertices.emplace_back(p.x, p.y, p.z);
  const auto n = static_cast<pcl::index_t>(out.vertices.size());
  for (std::size_t pi = 0; pi < mesh.polygons.size(); ++pi) {
    const auto& idx = mesh.polygons[pi].vertices;
    for (const auto i : idx)
      if (i >= n)
        throw InputError("fromPolygonMesh: polygon " + std::to_string(pi) + " indexes vertex " +
                         std::to_string(i) + " of " + std::to_string(n));
    for (std::size_t k = 2; k < idx.size(); ++k)
      out.triangles.emplace_back(idx[0], idx[k - 1], idx[k]);
  }
  return out;
}

}  // namespace pcl_grasp
