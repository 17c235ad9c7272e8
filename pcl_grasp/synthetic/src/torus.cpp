#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/synthetic/lathe.h>
#include <pcl_grasp/synthetic/torus.h>

#include <cmath>
#include <string>

namespace pcl_grasp
{
namespace synthetic
{
TriangleMesh
makeTorusSegment(float major_radius, float minor_radius, float start_angle_rad, float end_angle_rad,
                 int arc_segments, int tube_segments)
{
  const std::string who = "makeTorusSegment: ";
  if (!std::isfinite(minor_radius) || !(minor_radius > 0.f))
    throw ParameterError(who + "minor_radius must be a positive finite number");
  if (!std::isfinite(major_radius) || !(major_radius > minor_radius))
    throw ParameterError(who + "major_radius must be finite and greater than minor_radius");
  const double span = static_cast<double>(end_angle_rad) - start_angle_rad;
  if (!std::isfinite(span) || !(span > 0.0) || span > 2.0 * M_PI + 1e-6)
    throw ParameterError(who + "end_angle_rad - start_angle_rad must be in (0, 2 pi]");
  if (arc_segments < 1 || arc_segments > kMaxSegments)
    throw ParameterError(who + "arc_segments must be in [1, " + std::to_string(kMaxSegments) + "]");
  if (tube_segments < 3 || tube_segments > kMaxSegments)
    throw ParameterError(who + "tube_segments must be in [3, " + std::to_string(kMaxSegments) +
                         "]");

  TriangleMesh mesh;
  for (int i = 0; i <= arc_segments; ++i) {
    const double phi = start_angle_rad + span * i / arc_segments;
    for (int j = 0; j < tube_segments; ++j) {
      const double psi = 2.0 * M_PI * j / tube_segments;
      const double rho = major_radius + minor_radius * std::cos(psi);
      mesh.vertices.emplace_back(static_cast<float>(rho * std::cos(phi)),
                                 static_cast<float>(rho * std::sin(phi)),
                                 static_cast<float>(minor_radius * std::sin(psi)));
    }
  }
  const int start_centre = static_cast<int>(mesh.vertices.size());
  mesh.vertices.emplace_back(major_radius * std::cos(static_cast<double>(start_angle_rad)),
                             major_radius * std::sin(static_cast<double>(start_angle_rad)), 0.f);
  const int end_centre = start_centre + 1;
  mesh.vertices.emplace_back(major_radius * std::cos(static_cast<double>(end_angle_rad)),
                             major_radius * std::sin(static_cast<double>(end_angle_rad)), 0.f);

  auto ring = [tube_segments](int i, int j) { return i * tube_segments + j % tube_segments; };
  for (int i = 0; i < arc_segments; ++i)
    for (int j = 0; j < tube_segments; ++j) {
      const int a = ring(i, j), b = ring(i + 1, j), c = ring(i + 1, j + 1), d = ring(i, j + 1);
      mesh.triangles.emplace_back(a, b, c);
      mesh.triangles.emplace_back(a, c, d);
    }
  // Increasing psi turns about the backward tangent, so this order faces each cap outward.
  for (int j = 0; j < tube_segments; ++j) {
    mesh.triangles.emplace_back(start_centre, ring(0, j), ring(0, j + 1));
    mesh.triangles.emplace_back(end_centre, ring(arc_segments, j + 1), ring(arc_segments, j));
  }
  return mesh;
}

}  // namespace synthetic
}  // namespace pcl_grasp
