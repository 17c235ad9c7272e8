#pragma once

// Plain checks on generated meshes, shared by the synthetic-object tests.

#include <pcl_grasp/core/triangle_mesh.h>

#include <cmath>
#include <map>
#include <numeric>
#include <utility>
#include <vector>

namespace mesh_checks
{
/** Signed volume by the divergence theorem: positive only if closed and wound outward. */
inline double
signedVolume(const pcl_grasp::TriangleMesh& mesh)
{
  double volume = 0.0;
  for (const auto& t : mesh.triangles)
    volume += mesh.vertices[t[0]].cast<double>().dot(
                  mesh.vertices[t[1]].cast<double>().cross(mesh.vertices[t[2]].cast<double>())) /
              6.0;
  return volume;
}

/** Every directed edge appears once and its reverse once: closed and consistently wound. For a mesh
 * of several parts that share no vertex this holds exactly when it holds for each part. */
inline bool
isWatertight(const pcl_grasp::TriangleMesh& mesh)
{
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k)
      ++edges[{t[k], t[(k + 1) % 3]}];
  for (const auto& [edge, count] : edges) {
    const auto reverse = edges.find({edge.second, edge.first});
    if (count != 1 || reverse == edges.end() || reverse->second != 1)
      return false;
  }
  return !mesh.triangles.empty();
}

inline bool
hasDegenerateTriangle(const pcl_grasp::TriangleMesh& mesh)
{
  for (std::size_t i = 0; i < mesh.size(); ++i)
    if (!(mesh.triangleArea(i) > 0.f))
      return true;
  return false;
}

/** The mesh split into parts connected through shared vertices, each with its own vertex array. */
inline std::vector<pcl_grasp::TriangleMesh>
connectedParts(const pcl_grasp::TriangleMesh& mesh)
{
  std::vector<int> parent(mesh.vertices.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&parent](int v) {
    while (parent[v] != v)
      v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const auto& t : mesh.triangles)
    for (int k = 1; k < 3; ++k)
      parent[root(t[k])] = root(t[0]);
  std::map<int, pcl_grasp::TriangleMesh> parts;
  std::map<int, std::map<int, int>> remap;
  for (const auto& t : mesh.triangles) {
    const int r = root(t[0]);
    auto& part = parts[r];
    auto& index = remap[r];
    Eigen::Vector3i local;
    for (int k = 0; k < 3; ++k) {
      const auto it = index.find(t[k]);
      if (it != index.end())
        local[k] = it->second;
      else {
        local[k] = index[t[k]] = static_cast<int>(part.vertices.size());
        part.vertices.push_back(mesh.vertices[t[k]]);
      }
    }
    part.triangles.push_back(local);
  }
  std::vector<pcl_grasp::TriangleMesh> out;
  for (auto& [r, part] : parts)
    out.push_back(std::move(part));
  return out;
}

/** k = n sin(2 pi / n) / (2 pi): the volume of a lathe with n segments over that of the smooth
 * solid. */
inline double
polygonFactor(int segments)
{
  return segments * std::sin(2.0 * M_PI / segments) / (2.0 * M_PI);
}

}  // namespace mesh_checks
