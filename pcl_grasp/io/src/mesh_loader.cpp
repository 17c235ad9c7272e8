#include <pcl_grasp/io/geometry_reader.h>
#include <pcl_grasp/io/mesh_loader.h>

#include "reader_detail.h"

#include <utility>

namespace pcl_grasp
{
namespace io
{
TriangleMesh
toTriangleMesh(const Geometry& geometry)
{
  TriangleMesh mesh;
  mesh.vertices = geometry.points;
  mesh.triangles = geometry.triangles;
  return mesh;
}

TriangleMesh
loadMesh(const std::string& path, const LoadOptions& options)
{
  validateLoadOptions(options);
  Geometry geometry = readGeometry(path, options.limits);
  if (!geometry.isMesh())
    detail::fail(path, "no faces (a point set of " + std::to_string(geometry.points.size()) +
                           " points" +
                           (geometry.dropped_faces > 0
                                ? ", " + std::to_string(geometry.dropped_faces) + " faces dropped"
                                : std::string()) +
                           "); a mesh is needed");
  transformGeometry(geometry, options);
  TriangleMesh mesh;  // moved, not copied: geometry is not used again
  mesh.vertices = std::move(geometry.points);
  mesh.triangles = std::move(geometry.triangles);
  return mesh;
}

}  // namespace io
}  // namespace pcl_grasp
