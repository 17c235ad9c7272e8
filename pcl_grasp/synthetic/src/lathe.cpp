#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/synthetic/lathe.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace pcl_grasp
{
namespace synthetic
{
namespace
{
void
validateProfile(const std::vector<Eigen::Vector2f>& profile_rz, int segments)
{
  if (segments < 3 || segments > kMaxSegments)
    throw ParameterError("makeLathe: segments must be in [3, " + std::to_string(kMaxSegments) +
                         "], got " + std::to_string(segments));
  const std::size_t n = profile_rz.size();
  if (n < 3)
    throw ParameterError("makeLathe: profile_rz needs at least 3 points, got " + std::to_string(n));
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2f& p = profile_rz[i];
    if (!p.allFinite() || p.x() < 0.f)
      throw ParameterError("makeLathe: profile_rz[" + std::to_string(i) +
                           "] must be finite with r >= 0");
    if (p == profile_rz[(i + 1) % n])
      throw ParameterError("makeLathe: profile_rz[" + std::to_string(i) + "] and profile_rz[" +
                           std::to_string((i + 1) % n) + "] are equal");
  }
}

/** Twice the signed area of the polygon in the (r, z) plane; positive if counter-clockwise. */
double
twiceSignedArea(const std::vector<Eigen::Vector2f>& profile_rz)
{
  double sum = 0.0;
  for (std::size_t i = 0; i < profile_rz.size(); ++i) {
    const Eigen::Vector2d a = profile_rz[i].cast<double>();
    const Eigen::Vector2d b = profile_rz[(i + 1) % profile_rz.size()].cast<double>();
    sum += a.x() * b.y() - b.x() * a.y();
  }
  return sum;
}
}  // namespace

TriangleMesh
makeLathe(const std::vector<Eigen::Vector2f>& profile_rz, int segments)
{
  validateProfile(profile_rz, segments);
  std::vector<Eigen::Vector2f> profile = profile_rz;
  const double area2 = twiceSignedArea(profile);
  if (!(std::abs(area2) > 0.0))
    throw ParameterError("makeLathe: profile_rz encloses no area");
  // Counter-clockwise in (r, z) makes the triangles below wind outward.
  if (area2 < 0.0)
    std::reverse(profile.begin(), profile.end());

  std::vector<double> cos_table(segments), sin_table(segments);
  for (int s = 0; s < segments; ++s) {
    const double angle = 2.0 * M_PI * s / segments;
    cos_table[s] = std::cos(angle);
    sin_table[s] = std::sin(angle);
  }

  const int n = static_cast<int>(profile.size());
  TriangleMesh mesh;
  std::vector<int> first_vertex(n);
  for (int i = 0; i < n; ++i) {
    const double r = profile[i].x();
    const float z = profile[i].y();
    first_vertex[i] = static_cast<int>(mesh.vertices.size());
    if (r == 0.0)
      mesh.vertices.emplace_back(0.f, 0.f, z);
    else
      for (int s = 0; s < segments; ++s)
        mesh.vertices.emplace_back(static_cast<float>(r * cos_table[s]),
                                   static_cast<float>(r * sin_table[s]), z);
  }
  auto on_axis = [&profile](int i) { return profile[i].x() == 0.f; };
  auto vertex = [&](int i, int s) {
    return on_axis(i) ? first_vertex[i] : first_vertex[i] + s % segments;
  };

  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    if (on_axis(i) && on_axis(j))
      continue;
    for (int s = 0; s < segments; ++s) {
      // Quad (a, b) on ring i, (d, c) on ring j; at a pole one of its two triangles collapses.
      const int a = vertex(i, s), b = vertex(i, s + 1), c = vertex(j, s + 1), d = vertex(j, s);
      if (!on_axis(i))
        mesh.triangles.emplace_back(a, b, c);
      if (!on_axis(j))
        mesh.triangles.emplace_back(a, c, d);
    }
  }
  return mesh;
}

}  // namespace synthetic
}  // namespace pcl_grasp
