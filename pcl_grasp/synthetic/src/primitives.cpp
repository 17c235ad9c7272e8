#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/synthetic/primitives.h>

#include <cmath>
#include <string>

namespace pcl_grasp
{
namespace synthetic
{
namespace
{
void
requirePositive(float value, const char* name, const char* function)
{
  if (!(value > 0.f) || !std::isfinite(value))
    throw ParameterError(std::string(function) + ": " + name + " must be a positive finite number");
}
}  // namespace

TriangleMesh
makeBox(float size_x, float size_y, float size_z)
{
  requirePositive(size_x, "size_x", "makeBox");
  requirePositive(size_y, "size_y", "makeBox");
  requirePositive(size_z, "size_z", "makeBox");
  const float hx = 0.5f * size_x, hy = 0.5f * size_y;
  TriangleMesh mesh;
  for (int i = 0; i < 8; ++i)
    mesh.vertices.emplace_back((i & 1) ? hx : -hx, (i & 2) ? hy : -hy, (i & 4) ? size_z : 0.f);
  // Each face as a quad wound counter-clockwise seen from outside.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    mesh.triangles.emplace_back(q[0], q[1], q[2]);
    mesh.triangles.emplace_back(q[0], q[2], q[3]);
  }
  return mesh;
}

TriangleMesh
makeSphere(float radius, int segments, int rings)
{
  requirePositive(radius, "radius", "makeSphere");
  if (segments < 3 || rings < 2)
    throw ParameterError("makeSphere: needs segments >= 3 and rings >= 2");
  TriangleMesh mesh;
  mesh.vertices.emplace_back(0.f, 0.f, 0.f);  // south pole, resting on the table
  for (int r = 1; r < rings; ++r) {
    const double polar = M_PI * r / rings;  // from the south pole
    for (int s = 0; s < segments; ++s) {
      const double azimuth = 2.0 * M_PI * s / segments;
      mesh.vertices.emplace_back(radius * std::sin(polar) * std::cos(azimuth),
                                 radius * std::sin(polar) * std::sin(azimuth),
                                 radius * (1.0 - std::cos(polar)));
    }
  }
  const int north = static_cast<int>(mesh.vertices.size());
  mesh.vertices.emplace_back(0.f, 0.f, 2.f * radius);
  auto ring_vertex = [segments](int r, int s) { return 1 + (r - 1) * segments + (s % segments); };
  for (int s = 0; s < segments; ++s) {
    mesh.triangles.emplace_back(0, ring_vertex(1, s + 1), ring_vertex(1, s));
    for (int r = 1; r + 1 < rings; ++r) {
      const int a = ring_vertex(r, s), b = ring_vertex(r, s + 1);
      const int c = ring_vertex(r + 1, s + 1), d = ring_vertex(r + 1, s);
      mesh.triangles.emplace_back(a, b, c);
      mesh.triangles.emplace_back(a, c, d);
    }
    mesh.triangles.emplace_back(north, ring_vertex(rings - 1, s), ring_vertex(rings - 1, s + 1));
  }
  return mesh;
}

TriangleMesh
makeCylinder(float radius, float height, int segments)
{
  requirePositive(radius, "radius", "makeCylinder");
  requirePositive(height, "height", "makeCylinder");
  if (segments < 3)
    throw ParameterError("makeCylinder: needs segments >= 3");
  TriangleMesh mesh;
  mesh.vertices.emplace_back(0.f, 0.f, 0.f);
  mesh.vertices.emplace_back(0.f, 0.f, height);
  for (int s = 0; s < segments; ++s) {
    const double a = 2.0 * M_PI * s / segments;
    const float x = radius * std::cos(a), y = radius * std::sin(a);
    mesh.vertices.emplace_back(x, y, 0.f);
    mesh.vertices.emplace_back(x, y, height);
  }
  auto bottom = [segments](int s) { return 2 + 2 * (s % segments); };
  auto top = [segments](int s) { return 3 + 2 * (s % segments); };
  for (int s = 0; s < segments; ++s) {
    mesh.triangles.emplace_back(0, bottom(s + 1), bottom(s));
    mesh.triangles.emplace_back(1, top(s), top(s + 1));
    mesh.triangles.emplace_back(bottom(s), bottom(s + 1), top(s + 1));
    mesh.triangles.emplace_back(bottom(s), top(s + 1), top(s));
  }
  return mesh;
}

}  // namespace synthetic
}  // namespace pcl_grasp
