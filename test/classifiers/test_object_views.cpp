#include <pcl_grasp/classifiers/object_views.h>
#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/filters/virtual_scanner.h>
#include <pcl_grasp/synthetic/household_objects.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

using pcl_grasp::TriangleMesh;
using pcl_grasp::ViewProtocol;
using pcl_grasp::ViewProtocolParameters;
using pcl_grasp::ViewReport;

namespace
{
constexpr double kPi = 3.14159265358979323846;

/** Closest point on triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5). */
Eigen::Vector3d
closestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                  const Eigen::Vector3d& c)
{
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0)
    return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3)
    return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
    return a + ab * (d1 / (d1 - d3));
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6)
    return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
    return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

/** Distance from p to the mesh and the triangle that gives it, by brute force. */
double
distanceToMesh(const TriangleMesh& mesh, const Eigen::Vector3d& p, std::size_t& nearest)
{
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const Eigen::Vector3d q = closestOnTriangle(p, mesh.vertices[tri[0]].cast<double>(),
                                                mesh.vertices[tri[1]].cast<double>(),
                                                mesh.vertices[tri[2]].cast<double>());
    const double d = (q - p).norm();
    if (d < best) {
      best = d;
      nearest = t;
    }
  }
  return best;
}

float
maxZ(const pcl::PointCloud<pcl::PointXYZ>& cloud)
{
  float z = -std::numeric_limits<float>::infinity();
  for (const auto& p : cloud)
    z = std::max(z, p.z);
  return z;
}

float
minZ(const pcl::PointCloud<pcl::PointXYZ>& cloud)
{
  float z = std::numeric_limits<float>::infinity();
  for (const auto& p : cloud)
    z = std::min(z, p.z);
  return z;
}

/** Direction about +Z of the point farthest from the Z axis (the mug's handle tip), radians. */
double
farthestPointAzimuth(const pcl::PointCloud<pcl::PointXYZ>& cloud)
{
  double best = -1.0, azimuth = 0.0;
  for (const auto& p : cloud) {
    const double r = std::hypot(p.x, p.y);
    if (r > best) {
      best = r;
      azimuth = std::atan2(p.y, p.x);
    }
  }
  return azimuth;
}

double
angleDifference(double a, double b)
{
  return std::abs(std::remainder(a - b, 2.0 * kPi));
}

bool
sameClouds(const std::vector<pcl::PointCloud<pcl::PointXYZ>>& a,
           const std::vector<pcl::PointCloud<pcl::PointXYZ>>& b)
{
  if (a.size() != b.size())
    return false;
  for (std::size_t v = 0; v < a.size(); ++v) {
    if (a[v].size() != b[v].size())
      return false;
    for (std::size_t i = 0; i < a[v].size(); ++i)
      if (a[v][i].getVector3fMap() != b[v][i].getVector3fMap())
        return false;
  }
  return true;
}

const TriangleMesh&
mug()
{
  static const TriangleMesh mesh = pcl_grasp::synthetic::makeMug();
  return mesh;
}
}  // namespace

TEST(ObjectViewsFull, HasFullPointsStandingOnTheTable)
{
  ViewProtocolParameters p;
  const auto views = pcl_grasp::makeViews(mug(), ViewProtocol::full, p, 11);
  ASSERT_EQ(views.size(), 1u);
  EXPECT_EQ(views[0].size(), p.full_points);
  EXPECT_GE(minZ(views[0]), -1e-3f);
  EXPECT_NEAR(minZ(views[0]), 0.f, 1e-3f);
  EXPECT_NEAR(maxZ(views[0]), pcl_grasp::synthetic::MugParameters().height, 1e-3f);
}

TEST(ObjectViewsFull, MeshStandingElsewhereIsStoodOnTheTable)
{
  TriangleMesh lifted = mug();
  lifted.transform(Eigen::Affine3f(Eigen::Translation3f(0.3f, -0.2f, 0.5f)));
  const auto views = pcl_grasp::makeViews(lifted, ViewProtocol::full, {}, 11);
  ASSERT_EQ(views.size(), 1u);
  EXPECT_NEAR(minZ(views[0]), 0.f, 1e-3f);
  double cx = 0.0, cy = 0.0;
  for (const auto& q : views[0]) {
    cx += q.x;
    cy += q.y;
  }
  EXPECT_NEAR(cx / views[0].size(), 0.0, 1e-5);
  EXPECT_NEAR(cy / views[0].size(), 0.0, 1e-5);
}

TEST(ObjectViewsFull, YawTurnsTheHandleButKeepsTheHeight)
{
  // makeMug puts the handle along +X, so in a view it points along the reported yaw.
  ViewReport report_a, report_b;
  const auto a = pcl_grasp::makeViews(mug(), ViewProtocol::full, {}, 1, &report_a);
  const auto b = pcl_grasp::makeViews(mug(), ViewProtocol::full, {}, 2, &report_b);
  ASSERT_EQ(report_a.poses.size(), 1u);
  ASSERT_EQ(report_b.poses.size(), 1u);
  ASSERT_GT(angleDifference(report_a.poses[0].yaw_rad, report_b.poses[0].yaw_rad), 0.5);
  EXPECT_LT(angleDifference(farthestPointAzimuth(a[0]), report_a.poses[0].yaw_rad), 0.15);
  EXPECT_LT(angleDifference(farthestPointAzimuth(b[0]), report_b.poses[0].yaw_rad), 0.15);
  EXPECT_NEAR(maxZ(a[0]), maxZ(b[0]), 1e-3f);
  EXPECT_NEAR(minZ(a[0]), minZ(b[0]), 1e-3f);
}

TEST(ObjectViewsPartial, SingleViewsAreSmallerThanTheFullSample)
{
  ViewProtocolParameters p;
  ViewReport report;
  const auto views = pcl_grasp::makeViews(mug(), ViewProtocol::partial, p, 5, &report);
  ASSERT_EQ(views.size(), p.partial_views);
  EXPECT_EQ(report.skipped_views, 0u);
  ASSERT_EQ(report.poses.size(), views.size());
  for (const auto& view : views) {
    EXPECT_GE(view.size(), p.min_partial_points);
    EXPECT_LT(view.size(), p.full_points);
  }
}

TEST(ObjectViewsPartial, NoiselessPointsLieOnTheMeshAndFaceTheCamera)
{
  ViewProtocolParameters p;
  p.depth_noise = false;
  ViewReport report;
  const auto views = pcl_grasp::makeViews(mug(), ViewProtocol::partial, p, 9, &report);
  ASSERT_EQ(views.size(), p.partial_views);
  for (std::size_t v = 0; v < views.size(); ++v) {
    TriangleMesh placed = mug();
    placed.transform(report.poses[v].mesh_to_view);
    const Eigen::Vector3d eye = views[v].sensor_origin_.head<3>().cast<double>();
    // The view frame puts the camera on the -X side, in the XZ plane, above the table.
    EXPECT_LT(eye.x(), 0.0);
    EXPECT_NEAR(eye.y(), 0.0, 1e-4);
    EXPECT_GT(eye.z(), 0.0);
    const std::size_t stride = std::max<std::size_t>(1, views[v].size() / 150);
    std::size_t checked = 0, facing = 0;
    for (std::size_t i = 0; i < views[v].size(); i += stride) {
      const Eigen::Vector3d q = views[v][i].getVector3fMap().cast<double>();
      std::size_t t = 0;
      EXPECT_LT(distanceToMesh(placed, q, t), 2e-4) << "view " << v << ", point " << i;
      ++checked;
      if (placed.triangleNormal(t).cast<double>().dot(eye - q) > 0.0)
        ++facing;
    }
    // Grazing points on a silhouette may snap to the far side of a 4 mm wall.
    EXPECT_GE(facing, checked * 95 / 100) << "view " << v;
  }
}

TEST(ObjectViewsPartial, NoisyPointsStayNearTheMesh)
{
  ViewProtocolParameters p;
  ViewReport report;
  const auto views = pcl_grasp::makeViews(mug(), ViewProtocol::partial, p, 9, &report);
  ASSERT_EQ(views.size(), p.partial_views);
  // Farthest depth: camera distance plus the mug's half-width and handle.
  const double sigma = pcl_grasp::VirtualScanner::noiseSigma(
      static_cast<float>(p.max_camera_distance_m + 0.1));
  for (std::size_t v = 0; v < views.size(); ++v) {
    TriangleMesh placed = mug();
    placed.transform(report.poses[v].mesh_to_view);
    const std::size_t stride = std::max<std::size_t>(1, views[v].size() / 100);
    for (std::size_t i = 0; i < views[v].size(); i += stride) {
      std::size_t t = 0;
      EXPECT_LT(distanceToMesh(placed, views[v][i].getVector3fMap().cast<double>(), t), 5 * sigma);
    }
  }
}

TEST(ObjectViewsPartial, SameSeedsSameViewsOtherSeedOtherViews)
{
  ViewProtocolParameters p;
  p.partial_views = 2;
  const auto a = pcl_grasp::makeViews(mug(), ViewProtocol::partial, p, 3);
  const auto b = pcl_grasp::makeViews(mug(), ViewProtocol::partial, p, 3);
  const auto c = pcl_grasp::makeViews(mug(), ViewProtocol::partial, p, 4);
  p.seed = 2;
  const auto d = pcl_grasp::makeViews(mug(), ViewProtocol::partial, p, 3);
  EXPECT_TRUE(sameClouds(a, b));
  EXPECT_FALSE(sameClouds(a, c));
  EXPECT_FALSE(sameClouds(a, d));
}

TEST(ObjectViewsPartial, TinyFarObjectIsSkippedAndCounted)
{
  // A mug shrunk to 4 mm covers a few pixels at 0.6 m or more: never 200 points.
  TriangleMesh tiny = mug();
  tiny.transform(Eigen::Affine3f(Eigen::Scaling(0.05f)));
  ViewProtocolParameters p;
  p.partial_views = 3;
  p.max_redraws = 2;
  ViewReport report;
  std::vector<pcl::PointCloud<pcl::PointXYZ>> views;
  ASSERT_NO_THROW(views = pcl_grasp::makeViews(tiny, ViewProtocol::partial, p, 1, &report));
  EXPECT_TRUE(views.empty());
  EXPECT_EQ(report.skipped_views, 3u);
  EXPECT_EQ(report.redraws, 9u);
  EXPECT_TRUE(report.poses.empty());
}

TEST(ObjectViews, RejectsBadParametersAndEmptyMesh)
{
  ViewProtocolParameters p;
  p.partial_views = 0;
  EXPECT_THROW(pcl_grasp::makeViews(mug(), ViewProtocol::partial, p, 1), pcl_grasp::ParameterError);
  p = {};
  p.max_camera_distance_m = 0.5;  // below the minimum 0.6
  EXPECT_THROW(pcl_grasp::makeViews(mug(), ViewProtocol::partial, p, 1), pcl_grasp::ParameterError);
  p = {};
  p.full_points = 0;
  EXPECT_THROW(pcl_grasp::makeViews(mug(), ViewProtocol::full, p, 1), pcl_grasp::ParameterError);
  EXPECT_THROW(pcl_grasp::makeViews(TriangleMesh(), ViewProtocol::full, {}, 1),
               pcl_grasp::InputError);
}

TEST(ObjectViews, ProtocolNamesRoundTrip)
{
  EXPECT_EQ(pcl_grasp::parseViewProtocol(pcl_grasp::toString(ViewProtocol::full)),
            ViewProtocol::full);
  EXPECT_EQ(pcl_grasp::parseViewProtocol("partial"), ViewProtocol::partial);
  EXPECT_THROW(pcl_grasp::parseViewProtocol("side"), pcl_grasp::ParameterError);
}

TEST(ObjectViewsPartial, RenderersTakeTurnsWithTheSameDraws)
{
  ViewProtocolParameters scanner_only, both;
  scanner_only.depth_noise = both.depth_noise = false;
  both.renderers = {pcl_grasp::ViewRenderer::scanner, pcl_grasp::ViewRenderer::hpr};
  ViewReport a, b;
  const auto scanner_views =
      pcl_grasp::makeViews(mug(), ViewProtocol::partial, scanner_only, 9, &a);
  const auto mixed_views = pcl_grasp::makeViews(mug(), ViewProtocol::partial, both, 9, &b);
  ASSERT_EQ(mixed_views.size(), 4u);
  ASSERT_EQ(scanner_views.size(), 4u);
  for (std::size_t v = 0; v < 4; ++v) {
    EXPECT_EQ(b.poses[v].renderer,
              v % 2 == 0 ? pcl_grasp::ViewRenderer::scanner : pcl_grasp::ViewRenderer::hpr);
    EXPECT_EQ(a.poses[v].yaw_rad, b.poses[v].yaw_rad);
    EXPECT_EQ(a.poses[v].azimuth_rad, b.poses[v].azimuth_rad);
  }
  EXPECT_TRUE(sameClouds({scanner_views[0]}, {mixed_views[0]}));
  EXPECT_FALSE(sameClouds({scanner_views[1]}, {mixed_views[1]}));
  // The HPR view, noiseless, lies on the mesh, in the same frame convention (camera on -X).
  TriangleMesh placed = mug();
  placed.transform(b.poses[1].mesh_to_view);
  const auto& hpr_view = mixed_views[1];
  EXPECT_LT(hpr_view.sensor_origin_.x(), 0.f);
  EXPECT_NEAR(hpr_view.sensor_origin_.y(), 0.f, 1e-4);
  const Eigen::Vector3f forward = hpr_view.sensor_orientation_ * Eigen::Vector3f::UnitZ();
  EXPECT_GT(forward.x(), 0.f);
  for (std::size_t i = 0; i < hpr_view.size(); i += 50) {
    std::size_t t = 0;
    EXPECT_LT(distanceToMesh(placed, hpr_view[i].getVector3fMap().cast<double>(), t), 2e-4);
  }
}

TEST(ObjectViewsPartial, NoiseScaleIsDrawnPerViewInItsRange)
{
  ViewProtocolParameters p;
  p.min_noise_scale = 0.5;
  p.max_noise_scale = 3.0;
  p.partial_views = 6;
  ViewReport report, again;
  const auto views = pcl_grasp::makeViews(mug(), ViewProtocol::partial, p, 5, &report);
  EXPECT_TRUE(sameClouds(views, pcl_grasp::makeViews(mug(), ViewProtocol::partial, p, 5, &again)));
  ASSERT_EQ(report.poses.size(), 6u);
  double lowest = 10.0, highest = 0.0;
  for (const auto& pose : report.poses) {
    EXPECT_GE(pose.noise_scale, 0.5);
    EXPECT_LE(pose.noise_scale, 3.0);
    lowest = std::min(lowest, pose.noise_scale);
    highest = std::max(highest, pose.noise_scale);
  }
  EXPECT_LT(lowest, highest);
  // The default range [1, 1] draws nothing: the views are those of an explicit scale of 1.
  ViewProtocolParameters fixed;
  fixed.min_noise_scale = fixed.max_noise_scale = 1.0;
  EXPECT_TRUE(sameClouds(pcl_grasp::makeViews(mug(), ViewProtocol::partial, {}, 5),
                         pcl_grasp::makeViews(mug(), ViewProtocol::partial, fixed, 5)));
}

TEST(ObjectViews, RejectsBadRendererAndNoiseParameters)
{
  ViewProtocolParameters p;
  p.renderers.clear();
  EXPECT_THROW(pcl_grasp::validateViewProtocolParameters(p), pcl_grasp::ParameterError);
  p = {};
  p.min_noise_scale = 2.0;
  p.max_noise_scale = 1.0;
  EXPECT_THROW(pcl_grasp::validateViewProtocolParameters(p), pcl_grasp::ParameterError);
  p = {};
  p.min_noise_scale = -0.1;
  EXPECT_THROW(pcl_grasp::validateViewProtocolParameters(p), pcl_grasp::ParameterError);
  p = {};
  p.hpr_radius_factor = 1.0;
  EXPECT_THROW(pcl_grasp::validateViewProtocolParameters(p), pcl_grasp::ParameterError);
  p = {};
  p.hpr_sample_points = 3;
  EXPECT_THROW(pcl_grasp::validateViewProtocolParameters(p), pcl_grasp::ParameterError);
}

TEST(ObjectViews, RendererNamesRoundTrip)
{
  const auto both = pcl_grasp::parseViewRenderers("scanner, hpr");
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(both[1], pcl_grasp::ViewRenderer::hpr);
  EXPECT_EQ(pcl_grasp::toString(both), "scanner,hpr");
  EXPECT_THROW(pcl_grasp::parseViewRenderers(","), pcl_grasp::ParameterError);
  EXPECT_THROW(pcl_grasp::parseViewRenderer("raytracer"), pcl_grasp::ParameterError);
}

TEST(ObjectViewsPartial, SensorArtefactsDropPointsButNeverAddThem)
{
  ViewProtocolParameters ideal, real;
  ideal.depth_noise = real.depth_noise = false;
  real.max_incidence_deg = 80.0;
  real.edge_shadow_px = 3;
  real.min_height_m = 0.01;
  ViewReport ideal_report, real_report;
  const auto ideal_views =
      pcl_grasp::makeViews(mug(), ViewProtocol::partial, ideal, 5, &ideal_report);
  const auto real_views = pcl_grasp::makeViews(mug(), ViewProtocol::partial, real, 5, &real_report);
  ASSERT_EQ(ideal_views.size(), real_views.size());
  for (std::size_t v = 0; v < real_views.size(); ++v) {
    // The same draws (artefact_fraction 1 draws nothing): the same camera, a subset of its points.
    EXPECT_EQ(real_report.poses[v].azimuth_rad, ideal_report.poses[v].azimuth_rad);
    EXPECT_TRUE(real_report.poses[v].artefacts);
    EXPECT_LT(real_views[v].size(), ideal_views[v].size());
    EXPECT_GE(minZ(real_views[v]), 0.01f);
    EXPECT_LT(minZ(ideal_views[v]), 0.01f);
  }
  // None of them: the views of an ideal camera.
  ViewProtocolParameters none = real;
  none.artefact_fraction = 0.0;
  EXPECT_TRUE(sameClouds(pcl_grasp::makeViews(mug(), ViewProtocol::partial, none, 5), ideal_views));
}

TEST(ObjectViewsPartial, ArtefactFractionIsDrawnPerView)
{
  ViewProtocolParameters p;
  p.depth_noise = false;
  p.min_height_m = 0.02;
  p.artefact_fraction = 0.5;
  p.partial_views = 12;
  ViewReport report;
  const auto views = pcl_grasp::makeViews(mug(), ViewProtocol::partial, p, 5, &report);
  ASSERT_EQ(views.size(), report.poses.size());
  std::size_t with = 0;
  for (std::size_t v = 0; v < views.size(); ++v) {
    with += report.poses[v].artefacts;
    if (report.poses[v].artefacts)
      EXPECT_GE(minZ(views[v]), 0.02f);
    else
      EXPECT_LT(minZ(views[v]), 0.02f);
  }
  EXPECT_GT(with, 0u);
  EXPECT_LT(with, views.size());
}

TEST(ObjectViews, RejectsBadSensorArtefactParameters)
{
  const auto rejects = [](auto edit) {
    ViewProtocolParameters p;
    edit(p);
    EXPECT_THROW(pcl_grasp::validateViewProtocolParameters(p), pcl_grasp::ParameterError);
  };
  rejects([](ViewProtocolParameters& p) { p.max_incidence_deg = 0.0; });
  rejects([](ViewProtocolParameters& p) { p.max_incidence_deg = 95.0; });
  rejects([](ViewProtocolParameters& p) { p.edge_shadow_px = -1; });
  rejects([](ViewProtocolParameters& p) { p.edge_shadow_px = 17; });
  rejects([](ViewProtocolParameters& p) { p.edge_jump_m = 0.0; });
  rejects([](ViewProtocolParameters& p) { p.min_height_m = -0.01; });
  rejects([](ViewProtocolParameters& p) { p.min_height_m = std::nan(""); });
  rejects([](ViewProtocolParameters& p) { p.artefact_fraction = 1.5; });
}
