#include "mesh_checks.h"

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/synthetic/torus.h>

#include <gtest/gtest.h>

#include <cmath>

using mesh_checks::hasDegenerateTriangle;
using mesh_checks::isWatertight;
using mesh_checks::signedVolume;
using pcl_grasp::synthetic::makeTorusSegment;

namespace
{
/** Exact volume of the polygonal torus segment (derived in torus.h's comment). */
double
polygonalTorusVolume(double major, double minor, double span, int arc, int tube)
{
  return arc * std::sin(span / arc) * major * 0.5 * tube * minor * minor *
         std::sin(2.0 * M_PI / tube);
}
}  // namespace

TEST(TorusSegment, HalfTorusIsClosedWithExactPolygonalVolume)
{
  const auto mesh = makeTorusSegment(0.03f, 0.006f, -0.5f * M_PI, 0.5f * M_PI, 16, 12);
  EXPECT_TRUE(isWatertight(mesh));
  EXPECT_FALSE(hasDegenerateTriangle(mesh));
  const double expected = polygonalTorusVolume(0.03, 0.006, M_PI, 16, 12);
  EXPECT_NEAR(signedVolume(mesh), expected, 1e-4 * expected);
}

TEST(TorusSegment, FullTurnIsStillClosed)
{
  const auto mesh = makeTorusSegment(1.f, 0.25f, 0.f, 2.f * M_PI, 24, 8);
  EXPECT_TRUE(isWatertight(mesh));
  const double expected = polygonalTorusVolume(1.0, 0.25, 2.0 * M_PI, 24, 8);
  EXPECT_NEAR(signedVolume(mesh), expected, 1e-4 * expected);
}

TEST(TorusSegment, OutermostPointOfASymmetricArcIsAVertexOnPlusX)
{
  const auto mesh = makeTorusSegment(0.03f, 0.006f, -1.f, 1.f, 8, 12);
  Eigen::Vector3f lo, hi;
  mesh.getBounds(lo, hi);
  EXPECT_NEAR(hi.x(), 0.036f, 1e-6f);
  EXPECT_NEAR(hi.z(), 0.006f, 1e-6f);
  EXPECT_NEAR(lo.z(), -0.006f, 1e-6f);
  EXPECT_NEAR(hi.y(), 0.036f * std::sin(1.0), 1e-6f);
}

TEST(TorusSegment, CapsFaceAlongTheArcEnds)
{
  // Half turn from +X to -X through +Y: both caps lie in the plane y = 0 and face -Y.
  const auto mesh = makeTorusSegment(1.f, 0.2f, 0.f, M_PI, 8, 6);
  int cap_triangles = 0;
  for (std::size_t i = 0; i < mesh.size(); ++i) {
    const auto& t = mesh.triangles[i];
    bool in_plane = true;
    for (int k = 0; k < 3; ++k)
      in_plane &= std::abs(mesh.vertices[t[k]].y()) < 1e-6f;
    if (in_plane) {
      ++cap_triangles;
      EXPECT_NEAR(mesh.triangleNormal(i).y(), -1.f, 1e-5f);
    }
  }
  EXPECT_EQ(cap_triangles, 12);
}

TEST(TorusSegment, BadParametersAreParameterErrors)
{
  using pcl_grasp::ParameterError;
  EXPECT_THROW(makeTorusSegment(1.f, 0.f, 0.f, 1.f), ParameterError);
  EXPECT_THROW(makeTorusSegment(1.f, 1.f, 0.f, 1.f), ParameterError);   // tube meets the axis
  EXPECT_THROW(makeTorusSegment(1.f, 0.1f, 1.f, 1.f), ParameterError);  // empty arc
  EXPECT_THROW(makeTorusSegment(1.f, 0.1f, 0.f, 7.f), ParameterError);  // more than a turn
  EXPECT_THROW(makeTorusSegment(1.f, 0.1f, 0.f, NAN), ParameterError);
  EXPECT_THROW(makeTorusSegment(1.f, 0.1f, 0.f, 1.f, 0, 8), ParameterError);
  EXPECT_THROW(makeTorusSegment(1.f, 0.1f, 0.f, 1.f, 8, 2), ParameterError);
}
