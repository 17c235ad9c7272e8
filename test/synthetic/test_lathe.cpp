#include "mesh_checks.h"

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/synthetic/lathe.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using mesh_checks::hasDegenerateTriangle;
using mesh_checks::isWatertight;
using mesh_checks::polygonFactor;
using mesh_checks::signedVolume;
using pcl_grasp::synthetic::makeLathe;
using Profile = std::vector<Eigen::Vector2f>;

TEST(Lathe, CylinderProfileIsClosedAndOutwardWithExactPolygonVolume)
{
  const float r = 0.04f, h = 0.1f;
  const int n = 32;
  const auto mesh = makeLathe({{0.f, 0.f}, {r, 0.f}, {r, h}, {0.f, h}}, n);
  EXPECT_TRUE(isWatertight(mesh));
  EXPECT_FALSE(hasDegenerateTriangle(mesh));
  const double expected = polygonFactor(n) * M_PI * r * r * h;
  EXPECT_NEAR(signedVolume(mesh), expected, 1e-5 * expected);
  // A convex solid around the axis: every face looks away from the axis point at its height.
  for (std::size_t i = 0; i < mesh.size(); ++i) {
    const auto& t = mesh.triangles[i];
    const Eigen::Vector3f centroid =
        (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3.f;
    const Eigen::Vector3f inside(0.f, 0.f, 0.5f * h);
    EXPECT_GT(mesh.triangleNormal(i).dot(centroid - inside), 0.f) << "triangle " << i;
  }
}

TEST(Lathe, ClockwiseProfileGivesTheSameOutwardSolid)
{
  Profile profile = {{0.f, 0.f}, {0.03f, 0.f}, {0.03f, 0.05f}, {0.f, 0.05f}};
  const double ccw = signedVolume(makeLathe(profile, 24));
  std::reverse(profile.begin(), profile.end());
  const auto cw = makeLathe(profile, 24);
  EXPECT_TRUE(isWatertight(cw));
  EXPECT_GT(ccw, 0.0);
  EXPECT_NEAR(signedVolume(cw), ccw, 1e-12);
}

TEST(Lathe, AxisPointsBecomeSinglePoleVertices)
{
  const float r = 0.05f, h = 0.08f;
  const int n = 40;
  const auto cone = makeLathe({{0.f, 0.f}, {r, 0.f}, {0.f, h}}, n);
  EXPECT_EQ(cone.vertices.size(), static_cast<std::size_t>(n + 2));
  EXPECT_EQ(cone.triangles.size(), static_cast<std::size_t>(2 * n));
  EXPECT_TRUE(isWatertight(cone));
  EXPECT_FALSE(hasDegenerateTriangle(cone));
  const double expected = polygonFactor(n) * M_PI * r * r * h / 3.0;
  EXPECT_NEAR(signedVolume(cone), expected, 1e-5 * expected);
}

TEST(Lathe, SlantedBandIsAnExactPolygonalFrustum)
{
  const double r1 = 0.03, r2 = 0.045, h = 0.07;
  const int n = 12;  // coarse, so that a wrong volume formula would show
  const auto mesh =
      makeLathe({{0.f, 0.f}, {float(r1), 0.f}, {float(r2), float(h)}, {0.f, float(h)}}, n);
  EXPECT_TRUE(isWatertight(mesh));
  const double expected = polygonFactor(n) * M_PI * h / 3.0 * (r1 * r1 + r1 * r2 + r2 * r2);
  EXPECT_NEAR(signedVolume(mesh), expected, 1e-5 * expected);
}

TEST(Lathe, ThinWalledVesselIsOneClosedSolid)
{
  const double outer = 0.04, inner = 0.036, h = 0.1, floor = 0.005;
  const int n = 64;
  const auto cup = makeLathe({{0.f, 0.f},
                              {float(outer), 0.f},
                              {float(outer), float(h)},
                              {float(inner), float(h)},
                              {float(inner), float(floor)},
                              {0.f, float(floor)}},
                             n);
  EXPECT_TRUE(isWatertight(cup));
  EXPECT_FALSE(hasDegenerateTriangle(cup));
  const double expected =
      polygonFactor(n) * M_PI * (outer * outer * h - inner * inner * (h - floor));
  EXPECT_NEAR(signedVolume(cup), expected, 1e-4 * expected);
}

TEST(Lathe, ProfileAwayFromTheAxisMakesARing)
{
  const int n = 48;
  const auto ring = makeLathe({{1.f, 0.f}, {2.f, 0.f}, {2.f, 1.f}, {1.f, 1.f}}, n);
  EXPECT_EQ(ring.vertices.size(), static_cast<std::size_t>(4 * n));
  EXPECT_TRUE(isWatertight(ring));
  const double expected = polygonFactor(n) * M_PI * (4.0 - 1.0) * 1.0;
  EXPECT_NEAR(signedVolume(ring), expected, 1e-5 * expected);
}

TEST(Lathe, FirstVertexOfEachRingIsOnPlusX)
{
  const auto mesh = makeLathe({{0.f, 0.f}, {0.02f, 0.f}, {0.02f, 0.03f}, {0.f, 0.03f}}, 7);
  Eigen::Vector3f lo, hi;
  mesh.getBounds(lo, hi);
  EXPECT_FLOAT_EQ(hi.x(), 0.02f);
  EXPECT_FLOAT_EQ(lo.z(), 0.f);
  EXPECT_FLOAT_EQ(hi.z(), 0.03f);
}

TEST(Lathe, BadProfilesAreParameterErrors)
{
  using pcl_grasp::ParameterError;
  const Profile square = {{0.f, 0.f}, {1.f, 0.f}, {1.f, 1.f}, {0.f, 1.f}};
  EXPECT_THROW(makeLathe({{0.f, 0.f}, {1.f, 0.f}}, 8), ParameterError);
  EXPECT_THROW(makeLathe({{0.f, 0.f}, {-1.f, 0.f}, {-1.f, 1.f}}, 8), ParameterError);
  EXPECT_THROW(makeLathe({{0.f, 0.f}, {1.f, NAN}, {1.f, 1.f}}, 8), ParameterError);
  EXPECT_THROW(makeLathe({{0.f, 0.f}, {1.f, 0.f}, {1.f, 0.f}, {1.f, 1.f}}, 8), ParameterError);
  EXPECT_THROW(makeLathe({{0.f, 0.f}, {1.f, 0.f}, {1.f, 1.f}, {0.f, 0.f}}, 8), ParameterError);
  EXPECT_THROW(makeLathe({{0.f, 0.f}, {0.f, 1.f}, {0.f, 2.f}}, 8), ParameterError);  // no area
  EXPECT_THROW(makeLathe(square, 2), ParameterError);
  EXPECT_THROW(makeLathe(square, pcl_grasp::synthetic::kMaxSegments + 1), ParameterError);
  EXPECT_NO_THROW(makeLathe(square, 3));
}
