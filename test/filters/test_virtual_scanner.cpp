#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/filters/virtual_scanner.h>
#include <pcl_grasp/synthetic/primitives.h>

#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

using pcl_grasp::TriangleMesh;
using pcl_grasp::VirtualScanner;

namespace
{
TriangleMesh::ConstPtr
share(const TriangleMesh& mesh)
{
  return std::make_shared<const TriangleMesh>(mesh);
}

/** Camera on the -Y side of the origin looking along +Y at height z, Z up: image x = world +X,
 * image y = world -Z, depth = world y - eye y. */
VirtualScanner::Parameters
frontView(float distance_to_origin_m, float z_m)
{
  VirtualScanner::Parameters p;
  p.eye = Eigen::Vector3f(0.f, -distance_to_origin_m, z_m);
  p.target = Eigen::Vector3f(0.f, 0.f, z_m);
  p.up = Eigen::Vector3f::UnitZ();
  return p;
}

/** Pixel centres inside [centre - half_px, centre + half_px]. */
int
pixelsCovered(double centre, double half_px)
{
  return static_cast<int>(std::floor(centre + half_px) - std::ceil(centre - half_px)) + 1;
}

template <typename PointT>
pcl::PointCloud<PointT>
scan(VirtualScanner& scanner, const TriangleMesh& mesh, const VirtualScanner::Parameters& p)
{
  scanner.setInputMesh(share(mesh));
  scanner.setParameters(p);
  pcl::PointCloud<PointT> cloud;
  scanner.scan(cloud);
  return cloud;
}

/** Ray of pixel (u, v) in the world frame, scaled so that its camera z component is 1. */
Eigen::Vector3d
pixelRay(const VirtualScanner& scanner, int u, int v)
{
  const auto& in = scanner.getParameters().intrinsics;
  const Eigen::Vector3d camera((u - in.cx) / in.fx, (v - in.cy) / in.fy, 1.0);
  return scanner.getCameraPose().linear().cast<double>() * camera;
}
}  // namespace

TEST(VirtualScanner, BoxSeenStraightOnGivesTheFrontFaceRectangleAtItsDistance)
{
  // Front face y = -0.075 at depth 1 m; its borders fall 0.125 px from pixel centres.
  const float size = 0.15f, distance = 1.0f;
  const auto box = pcl_grasp::synthetic::makeBox(size, size, size);
  VirtualScanner scanner;
  const auto p = frontView(distance + 0.5f * size, 0.5f * size);
  const auto cloud = scan<pcl::PointXYZ>(scanner, box, p);

  const auto& in = p.intrinsics;
  const double half_u = in.fx * 0.5 * size / distance, half_v = in.fy * 0.5 * size / distance;
  const int columns = pixelsCovered(in.cx, half_u), rows = pixelsCovered(in.cy, half_v);
  ASSERT_EQ(columns, 78);
  EXPECT_EQ(scanner.getVisiblePixelCount(), static_cast<std::size_t>(columns * rows));
  EXPECT_EQ(cloud.size(), static_cast<std::size_t>(columns * rows));
  for (const auto& point : cloud) {
    EXPECT_NEAR(point.y, -0.5f * size, 1e-5f);
    EXPECT_LE(std::abs(point.x), 0.5f * size + 1e-5f);
    EXPECT_GE(point.z, -1e-5f);
    EXPECT_LE(point.z, size + 1e-5f);
  }
  const auto& depth = scanner.getDepthImage();
  for (int v = 0; v < in.height; ++v)
    for (int u = 0; u < in.width; ++u) {
      const bool inside = std::abs(u - in.cx) <= half_u && std::abs(v - in.cy) <= half_v;
      const float z = depth[static_cast<std::size_t>(v) * in.width + u];
      if (inside)
        EXPECT_NEAR(z, distance, 1e-5f) << "pixel " << u << "," << v;
      else
        EXPECT_TRUE(std::isnan(z)) << "pixel " << u << "," << v;
    }
}

TEST(VirtualScanner, SphereGivesOnlyTheVisibleCapOnItsSurface)
{
  const float r = 0.1f, d = 0.8f;
  const auto sphere = pcl_grasp::synthetic::makeSphere(r, 192, 96);
  const Eigen::Vector3f centre(0.f, 0.f, r);
  VirtualScanner scanner;
  const auto p = frontView(d, r);
  const auto cloud = scan<pcl::PointXYZ>(scanner, sphere, p);
  ASSERT_GT(cloud.size(), 1000u);

  // Cells span pi/96 rad: the inscribed facets sink at most r (1 - cos(diagonal / 2)) < 3e-5 m,
  // and a front-facing facet reaches at most one cell diagonal past the analytic cap.
  const double cell_diagonal = std::sqrt(2.0) * M_PI / 96;
  const double cap_angle = std::acos(r / d);
  const Eigen::Vector3f to_eye = (p.eye - centre).normalized();
  for (const auto& point : cloud) {
    const Eigen::Vector3f radial = point.getVector3fMap() - centre;
    EXPECT_GT(radial.norm(), r - 3e-5f);
    EXPECT_LT(radial.norm(), r + 2e-6f);
    EXPECT_GT(radial.dot(to_eye), 0.f);
    EXPECT_LE(std::acos(radial.normalized().dot(to_eye)), cap_angle + cell_diagonal);
  }
  const auto& in = p.intrinsics;
  const float centre_depth = scanner.getDepthImage()[static_cast<std::size_t>(in.height / 2) *
                                                          in.width +
                                                      in.width / 2];
  EXPECT_NEAR(centre_depth, d - r, 3e-5f);
}

TEST(VirtualScanner, SphereSilhouetteIsTheAnalyticDisc)
{
  const float r = 0.1f, d = 0.8f;
  const auto sphere = pcl_grasp::synthetic::makeSphere(r, 192, 96);
  VirtualScanner scanner;
  const auto p = frontView(d, r);
  scan<pcl::PointXYZ>(scanner, sphere, p);

  // Rays within asin(r / d) of the line to the centre hit; the inscribed polyhedron's outline lies
  // inside the sphere's by less than its sagitta (3e-5 m at 0.8 m, 4e-5 rad).
  const double half_angle = std::asin(r / d);
  const Eigen::Vector3d to_centre = Eigen::Vector3d(0.0, d, 0.0).normalized();
  const auto& in = p.intrinsics;
  int checked = 0;
  for (int v = 0; v < in.height; ++v)
    for (int u = 0; u < in.width; ++u) {
      const double angle = std::acos(pixelRay(scanner, u, v).normalized().dot(to_centre));
      const std::size_t pixel = static_cast<std::size_t>(v) * in.width + u;
      const bool hit = !std::isnan(scanner.getDepthImage()[pixel]);
      if (angle < half_angle - 1e-4) {
        EXPECT_TRUE(hit) << "pixel " << u << "," << v;
        ++checked;
      }
      else if (angle > half_angle + 1e-5)
        EXPECT_FALSE(hit) << "pixel " << u << "," << v;
    }
  EXPECT_GT(checked, 10000);
}

TEST(VirtualScanner, SmallBoxBehindBigBoxIsInvisible)
{
  TriangleMesh big = pcl_grasp::synthetic::makeBox(0.3f, 0.3f, 0.3f);
  TriangleMesh small = pcl_grasp::synthetic::makeBox(0.05f, 0.05f, 0.05f);
  small.transform(Eigen::Affine3f(Eigen::Translation3f(0.f, 0.4f, 0.1f)));
  const auto p = frontView(1.15f, 0.15f);

  VirtualScanner scanner;
  ASSERT_GT(scan<pcl::PointXYZ>(scanner, small, p).size(), 100u);  // visible on its own

  TriangleMesh scene = big;
  scene.append(small);
  const auto cloud = scan<pcl::PointXYZ>(scanner, scene, p);
  ASSERT_GT(cloud.size(), 0u);
  for (const auto& point : cloud)
    EXPECT_NEAR(point.y, -0.15f, 1e-5f);
  for (int tri : scanner.getTriangleImage())
    EXPECT_LT(tri, static_cast<int>(big.size()));
}

TEST(VirtualScanner, NearestSurfaceWinsRegardlessOfWinding)
{
  const TriangleMesh box = pcl_grasp::synthetic::makeBox(0.2f, 0.2f, 0.2f);
  TriangleMesh mixed = box;
  for (std::size_t i = 0; i < mixed.triangles.size(); i += 2)
    std::swap(mixed.triangles[i][1], mixed.triangles[i][2]);
  const auto p = frontView(1.0f, 0.3f);  // eye above the top: front and top faces

  VirtualScanner scanner;
  scan<pcl::PointXYZ>(scanner, box, p);
  const std::vector<float> reference = scanner.getDepthImage();
  scan<pcl::PointXYZ>(scanner, mixed, p);
  const std::vector<float>& depth = scanner.getDepthImage();
  ASSERT_EQ(depth.size(), reference.size());
  std::size_t hits = 0;
  for (std::size_t i = 0; i < depth.size(); ++i) {
    ASSERT_EQ(std::isnan(depth[i]), std::isnan(reference[i])) << "pixel " << i;
    if (!std::isnan(depth[i])) {
      EXPECT_FLOAT_EQ(depth[i], reference[i]);
      ++hits;
    }
  }
  EXPECT_GT(hits, 1000u);
}

TEST(VirtualScanner, NormalsFaceTheCameraEvenOnInwardWoundFaces)
{
  TriangleMesh box = pcl_grasp::synthetic::makeBox(0.2f, 0.2f, 0.2f);
  for (auto& t : box.triangles)
    std::swap(t[1], t[2]);
  VirtualScanner scanner;
  const auto cloud = scan<pcl::PointNormal>(scanner, box, frontView(1.1f, 0.1f));
  ASSERT_GT(cloud.size(), 0u);
  for (const auto& point : cloud) {
    EXPECT_NEAR(point.normal_x, 0.f, 1e-6f);
    EXPECT_NEAR(point.normal_y, -1.f, 1e-6f);
    EXPECT_NEAR(point.normal_z, 0.f, 1e-6f);
  }
}

TEST(VirtualScanner, GroundPlaneCrossingTheCameraPlaneMatchesAnalyticRayCast)
{
  // A 20 m square floor reaches behind the camera, so both triangles cross the near plane.
  TriangleMesh floor;
  floor.vertices = {{-10.f, -10.f, 0.f}, {10.f, -10.f, 0.f}, {10.f, 10.f, 0.f}, {-10.f, 10.f, 0.f}};
  floor.triangles = {{0, 1, 2}, {0, 2, 3}};
  VirtualScanner::Parameters p;  // default pose: eye (0, -1, 0.5), target (0, 0, 0.05)
  VirtualScanner scanner;
  const auto cloud = scan<pcl::PointXYZ>(scanner, floor, p);
  for (const auto& point : cloud)
    ASSERT_NEAR(point.z, 0.f, 1e-5f);

  const auto& in = p.intrinsics;
  const Eigen::Vector3d eye = p.eye.cast<double>();
  std::size_t expected_hits = 0;
  for (int v = 0; v < in.height; ++v)
    for (int u = 0; u < in.width; ++u) {
      const Eigen::Vector3d ray = pixelRay(scanner, u, v);
      const float z = scanner.getDepthImage()[static_cast<std::size_t>(v) * in.width + u];
      if (!(ray.z() < 0.0)) {
        EXPECT_TRUE(std::isnan(z));
        continue;
      }
      const double depth = -eye.z() / ray.z();  // ray has unit camera z: the parameter is depth
      if (std::abs(depth - p.max_depth_m) < 1e-4 || std::abs(depth - p.min_depth_m) < 1e-4)
        continue;  // on a range limit: either answer is right
      if (depth > p.min_depth_m && depth < p.max_depth_m) {
        const Eigen::Vector3d hit = eye + depth * ray;
        ASSERT_LT(hit.head<2>().cwiseAbs().maxCoeff(), 10.0);  // the floor outreaches the range
        ++expected_hits;
        EXPECT_NEAR(z, depth, 1e-5 * depth) << "pixel " << u << "," << v;
      }
      else
        EXPECT_TRUE(std::isnan(z)) << "pixel " << u << "," << v;
    }
  EXPECT_GT(expected_hits, 100000u);
  EXPECT_NEAR(static_cast<double>(scanner.getVisiblePixelCount()), expected_hits, 640);
}

TEST(VirtualScanner, SurfaceNearerThanMinDepthOccludesWithoutMeasurement)
{
  TriangleMesh scene = pcl_grasp::synthetic::makeBox(0.6f, 0.6f, 0.6f);
  TriangleMesh blocker = pcl_grasp::synthetic::makeBox(0.1f, 0.01f, 0.1f);
  blocker.transform(Eigen::Affine3f(Eigen::Translation3f(0.f, -1.0f, 0.25f)));
  scene.append(blocker);
  // Blocker front face at depth 0.295 m (< 0.4 m), box front face at 1.0 m.
  const auto p = frontView(1.3f, 0.3f);
  VirtualScanner scanner;
  scan<pcl::PointXYZ>(scanner, scene, p);
  const auto& in = p.intrinsics;
  const auto& depth = scanner.getDepthImage();
  const std::size_t centre = static_cast<std::size_t>(in.height / 2) * in.width + in.width / 2;
  EXPECT_TRUE(std::isnan(depth[centre]));
  const std::size_t off_blocker = static_cast<std::size_t>(in.height / 2) * in.width + 20 +
                                  in.width / 2 + static_cast<std::size_t>(in.fx * 0.05f / 0.295f);
  EXPECT_NEAR(depth[off_blocker], 1.0f, 1e-5f);
}

TEST(VirtualScanner, NoiseOnAFlatFaceAtOneMetreHasTheKinectSigma)
{
  const auto box = pcl_grasp::synthetic::makeBox(0.6f, 0.6f, 0.6f);
  auto p = frontView(1.3f, 0.3f);  // front face at depth 1 m, about 315 x 315 pixels
  p.add_noise = true;
  p.seed = 7;
  VirtualScanner scanner;
  scan<pcl::PointXYZ>(scanner, box, p);
  double sum = 0.0, sum_sq = 0.0;
  std::size_t n = 0;
  for (float z : scanner.getDepthImage())
    if (!std::isnan(z)) {
      sum += z - 1.0;
      sum_sq += (z - 1.0) * (z - 1.0);
      ++n;
    }
  ASSERT_GT(n, 90000u);
  const double mean = sum / n, sigma = std::sqrt(sum_sq / n - mean * mean);
  const double expected = 0.0012 + 0.0019 * 0.6 * 0.6;
  EXPECT_NEAR(VirtualScanner::noiseSigma(1.0f), expected, 1e-7);
  EXPECT_NEAR(sigma, expected, 0.1 * expected);
  EXPECT_NEAR(mean, 0.0, 5.0 * expected / std::sqrt(static_cast<double>(n)));
}

TEST(VirtualScanner, NoiseScaleMultipliesEachPixelsDeviation)
{
  const auto box = pcl_grasp::synthetic::makeBox(0.6f, 0.6f, 0.6f);
  auto p = frontView(1.3f, 0.3f);  // front face at depth 1 m
  p.add_noise = true;
  p.seed = 7;
  VirtualScanner scanner;
  scan<pcl::PointXYZ>(scanner, box, p);
  const std::vector<float> unit = scanner.getDepthImage();
  p.noise_scale = 2.5f;
  scan<pcl::PointXYZ>(scanner, box, p);
  const std::vector<float>& scaled = scanner.getDepthImage();
  std::size_t n = 0;
  for (std::size_t i = 0; i < unit.size(); ++i)
    if (!std::isnan(unit[i])) {
      // Same seed, same deviates: only their scale changes.
      EXPECT_NEAR(scaled[i] - 1.0, 2.5 * (unit[i] - 1.0), 1e-6);
      ++n;
    }
  EXPECT_GT(n, 90000u);
}

TEST(VirtualScanner, NoiseMovesPointsAlongTheirPixelRays)
{
  const auto box = pcl_grasp::synthetic::makeBox(0.3f, 0.3f, 0.3f);
  auto p = frontView(1.15f, 0.15f);
  p.add_noise = true;
  p.organized = true;
  VirtualScanner scanner;
  const auto cloud = scan<pcl::PointXYZ>(scanner, box, p);
  const auto& in = p.intrinsics;
  std::size_t off_plane = 0;
  for (int v = 0; v < in.height; ++v)
    for (int u = 0; u < in.width; ++u) {
      const auto& point = cloud.at(u, v);
      if (!std::isfinite(point.z))
        continue;
      const Eigen::Vector3d ray = pixelRay(scanner, u, v);
      const Eigen::Vector3d offset = point.getVector3fMap().cast<double>() - p.eye.cast<double>();
      EXPECT_LT(offset.normalized().cross(ray.normalized()).norm(), 1e-6);
      off_plane += std::abs(point.y + 0.15f) > 1e-4f;
    }
  EXPECT_GT(off_plane, 1000u);  // the noise is there
}

TEST(VirtualScanner, GrazingDropoutKeepsExactlyThePixelsSeenWithinTheIncidenceLimit)
{
  const auto sphere = pcl_grasp::synthetic::makeSphere(0.1f, 96, 48);
  auto p = frontView(0.8f, 0.1f);
  VirtualScanner scanner;
  scan<pcl::PointXYZ>(scanner, sphere, p);
  const std::vector<float> all_depth = scanner.getDepthImage();
  const std::vector<int> all_triangles = scanner.getTriangleImage();

  // Reference: a pixel stays when its ray meets its facet within 60 degrees of the facet normal.
  const double min_cos = std::cos(60.0 * M_PI / 180.0);
  std::size_t expected = 0, dropped = 0;
  std::vector<bool> keep(all_depth.size(), false);
  const int width = p.intrinsics.width;
  for (std::size_t i = 0; i < all_triangles.size(); ++i) {
    if (all_triangles[i] < 0)
      continue;
    const auto& tri = sphere.triangles[static_cast<std::size_t>(all_triangles[i])];
    const Eigen::Vector3d a = sphere.vertices[tri[0]].cast<double>();
    const Eigen::Vector3d n = (sphere.vertices[tri[1]].cast<double>() - a)
                                  .cross(sphere.vertices[tri[2]].cast<double>() - a)
                                  .normalized();
    const Eigen::Vector3d ray = pixelRay(scanner, static_cast<int>(i % width),
                                         static_cast<int>(i / width)).normalized();
    keep[i] = std::abs(n.dot(ray)) >= min_cos;
    (keep[i] ? expected : dropped) += 1;
  }
  ASSERT_GT(dropped, 100u);  // the sphere's flanks

  p.max_incidence_deg = 60.f;
  const auto cloud = scan<pcl::PointXYZ>(scanner, sphere, p);
  EXPECT_EQ(cloud.size(), expected);
  const auto& depth = scanner.getDepthImage();
  for (std::size_t i = 0; i < depth.size(); ++i) {
    ASSERT_EQ(std::isnan(depth[i]), !keep[i]) << "pixel " << i;
    if (keep[i])
      EXPECT_EQ(depth[i], all_depth[i]);
  }
}

TEST(VirtualScanner, EdgeShadowDropsTheFarSurfaceNextToANearerOne)
{
  // A small box 0.2 m in front of a wall: the wall's pixels within 3 px of the box go.
  TriangleMesh scene = pcl_grasp::synthetic::makeBox(0.6f, 0.02f, 0.6f);
  TriangleMesh near_box = pcl_grasp::synthetic::makeBox(0.05f, 0.05f, 0.05f);
  near_box.transform(Eigen::Affine3f(Eigen::Translation3f(0.f, -0.2f, 0.275f)));
  scene.append(near_box);
  auto p = frontView(1.2f, 0.3f);
  VirtualScanner scanner;
  scan<pcl::PointXYZ>(scanner, scene, p);
  const std::vector<float> all_depth = scanner.getDepthImage();

  const int width = p.intrinsics.width, height = p.intrinsics.height, r = 3;
  std::size_t expected = 0, shadowed = 0;
  std::vector<bool> keep(all_depth.size(), false);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const float z = all_depth[static_cast<std::size_t>(v) * width + u];
      if (std::isnan(z))
        continue;
      bool near_edge = false;
      for (int dv = -r; dv <= r; ++dv)
        for (int du = -r; du <= r; ++du) {
          const int uu = u + du, vv = v + dv;
          if (uu >= 0 && uu < width && vv >= 0 && vv < height &&
              all_depth[static_cast<std::size_t>(vv) * width + uu] < z - 0.02f)
            near_edge = true;
        }
      keep[static_cast<std::size_t>(v) * width + u] = !near_edge;
      (near_edge ? shadowed : expected) += 1;
    }
  // The box's outline grown by 3 px on every side, minus the box itself.
  ASSERT_GT(shadowed, 4u * 3u * 20u);

  p.edge_shadow_px = r;
  p.edge_jump_m = 0.02f;
  const auto cloud = scan<pcl::PointXYZ>(scanner, scene, p);
  EXPECT_EQ(cloud.size(), expected);
  const auto& depth = scanner.getDepthImage();
  for (std::size_t i = 0; i < depth.size(); ++i)
    ASSERT_EQ(std::isnan(depth[i]), !keep[i]) << "pixel " << i;
  // Every pixel of the near box stays.
  for (const auto& point : cloud)
    if (point.y < -0.1f)
      EXPECT_NEAR(point.y, -0.225f, 1e-5f);
  std::size_t box_points = 0;
  for (const auto& point : cloud)
    box_points += point.y < -0.1f;
  std::size_t box_pixels = 0;
  for (float z : all_depth)
    box_pixels += !std::isnan(z) && z < 1.0f;
  EXPECT_EQ(box_points, box_pixels);
}

TEST(VirtualScanner, SameSeedSameCloudOtherSeedOtherCloud)
{
  const auto box = pcl_grasp::synthetic::makeBox(0.3f, 0.3f, 0.3f);
  auto p = frontView(1.15f, 0.15f);
  p.add_noise = true;
  p.seed = 3;
  VirtualScanner scanner;
  const auto first = scan<pcl::PointXYZ>(scanner, box, p);
  const auto again = scan<pcl::PointXYZ>(scanner, box, p);
  p.seed = 4;
  const auto other = scan<pcl::PointXYZ>(scanner, box, p);
  ASSERT_EQ(first.size(), again.size());
  ASSERT_EQ(first.size(), other.size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i].getVector3fMap(), again[i].getVector3fMap());
    differing += first[i].getVector3fMap() != other[i].getVector3fMap();
  }
  EXPECT_GT(differing, first.size() / 2);
}

TEST(VirtualScanner, OrganizedCloudHasOnePointPerPixelAndNaNForMisses)
{
  const auto box = pcl_grasp::synthetic::makeBox(0.2f, 0.2f, 0.2f);
  auto p = frontView(1.0f, 0.3f);
  p.organized = true;
  p.intrinsics.width = 160;
  p.intrinsics.height = 120;
  p.intrinsics.fx = p.intrinsics.fy = 130.f;
  p.intrinsics.cx = 79.5f;
  p.intrinsics.cy = 59.5f;
  VirtualScanner scanner;
  const auto cloud = scan<pcl::PointXYZ>(scanner, box, p);
  ASSERT_EQ(cloud.width, 160u);
  ASSERT_EQ(cloud.height, 120u);
  ASSERT_EQ(cloud.size(), 160u * 120u);
  EXPECT_TRUE(cloud.isOrganized());
  EXPECT_FALSE(cloud.is_dense);
  const Eigen::Affine3f world_to_camera = scanner.getCameraPose().inverse();
  std::size_t finite = 0;
  for (int v = 0; v < 120; ++v)
    for (int u = 0; u < 160; ++u) {
      const auto& point = cloud.at(u, v);
      const float z = scanner.getDepthImage()[static_cast<std::size_t>(v) * 160 + u];
      ASSERT_EQ(std::isfinite(point.x), !std::isnan(z));
      if (std::isnan(z))
        continue;
      ++finite;
      const Eigen::Vector3f c = world_to_camera * point.getVector3fMap();
      EXPECT_NEAR(c.z(), z, 1e-5f);
      EXPECT_NEAR(p.intrinsics.fx * c.x() / c.z() + p.intrinsics.cx, u, 1e-3f);
      EXPECT_NEAR(p.intrinsics.fy * c.y() / c.z() + p.intrinsics.cy, v, 1e-3f);
    }
  EXPECT_EQ(finite, scanner.getVisiblePixelCount());
  EXPECT_GT(finite, 100u);
}

TEST(VirtualScanner, CloudRecordsSensorPose)
{
  const auto box = pcl_grasp::synthetic::makeBox(0.2f, 0.2f, 0.2f);
  VirtualScanner::Parameters p;
  p.eye = Eigen::Vector3f(0.3f, -0.6f, 0.7f);
  p.target = Eigen::Vector3f(0.f, 0.f, 0.1f);
  VirtualScanner scanner;
  const auto cloud = scan<pcl::PointXYZ>(scanner, box, p);
  EXPECT_TRUE(cloud.sensor_origin_.head<3>().isApprox(p.eye));
  const Eigen::Vector3f view = (p.target - p.eye).normalized();
  EXPECT_TRUE((cloud.sensor_orientation_ * Eigen::Vector3f::UnitZ()).isApprox(view, 1e-5f));
  // Image up (-y) leans toward world up.
  EXPECT_LT((cloud.sensor_orientation_ * Eigen::Vector3f::UnitY()).z(), 0.f);
  const Eigen::Affine3f pose = scanner.getCameraPose();
  EXPECT_TRUE(pose.translation().isApprox(p.eye));
  EXPECT_TRUE(pose.linear().isApprox(cloud.sensor_orientation_.toRotationMatrix(), 1e-5f));
}

TEST(VirtualScanner, ViewThatSeesNothingGivesAnEmptyCloud)
{
  const auto box = pcl_grasp::synthetic::makeBox(0.2f, 0.2f, 0.2f);
  VirtualScanner::Parameters p = frontView(1.0f, 0.1f);
  p.target = Eigen::Vector3f(0.f, -2.f, 0.1f);  // looking away
  VirtualScanner scanner;
  const auto cloud = scan<pcl::PointXYZ>(scanner, box, p);
  EXPECT_TRUE(cloud.empty());
  EXPECT_EQ(scanner.getVisiblePixelCount(), 0u);
  for (float z : scanner.getDepthImage())
    ASSERT_TRUE(std::isnan(z));
}

TEST(VirtualScanner, LookAtSphericalPlacesTheEyeAndSeesTheTopFromAbove)
{
  const auto box = pcl_grasp::synthetic::makeBox(0.2f, 0.2f, 0.1f);
  const Eigen::Vector3f target(0.f, 0.f, 0.05f);
  VirtualScanner::Parameters p;
  VirtualScanner::lookAtSpherical(p, target, 0.5f, 0.6f, 1.2f);
  EXPECT_NEAR((p.eye - target).norm(), 1.2f, 1e-5f);
  EXPECT_NEAR(p.eye.z() - target.z(), 1.2f * std::sin(0.6f), 1e-5f);
  EXPECT_NEAR(std::atan2(p.eye.y(), p.eye.x()), 0.5f, 1e-5f);

  VirtualScanner::lookAtSpherical(p, target, 1.0f, static_cast<float>(M_PI / 2), 1.0f);
  VirtualScanner scanner;
  const auto cloud = scan<pcl::PointXYZ>(scanner, box, p);
  ASSERT_GT(cloud.size(), 1000u);
  for (const auto& point : cloud)
    EXPECT_NEAR(point.z, 0.1f, 1e-5f);
  EXPECT_THROW(VirtualScanner::lookAtSpherical(p, target, 0.f, 0.f, 0.f),
               pcl_grasp::ParameterError);
}

TEST(VirtualScanner, BadParametersNameTheirField)
{
  const auto box = share(pcl_grasp::synthetic::makeBox(0.2f, 0.2f, 0.2f));
  using Edit = std::function<void(VirtualScanner::Parameters&)>;
  const std::vector<std::pair<std::string, Edit>> cases = {
      {"intrinsics.width", [](auto& p) { p.intrinsics.width = 0; }},
      {"intrinsics.width", [](auto& p) { p.intrinsics.width = 8193; }},
      {"intrinsics.height", [](auto& p) { p.intrinsics.height = -1; }},
      {"intrinsics.fx", [](auto& p) { p.intrinsics.fx = 0.f; }},
      {"intrinsics.fy", [](auto& p) { p.intrinsics.fy = -5.f; }},
      {"eye and target", [](auto& p) { p.target = p.eye; }},
      {"noise_scale", [](auto& p) { p.noise_scale = -1.f; }},
      {"up", [](auto& p) { p.up = p.target - p.eye; }},
      {"up", [](auto& p) { p.up = Eigen::Vector3f::Zero(); }},
      {"min_depth_m", [](auto& p) { p.min_depth_m = p.max_depth_m; }},
      {"min_depth_m", [](auto& p) { p.min_depth_m = -1.f; }},
      {"max_incidence_deg", [](auto& p) { p.max_incidence_deg = 0.f; }},
      {"max_incidence_deg", [](auto& p) { p.max_incidence_deg = 91.f; }},
      {"edge_shadow_px", [](auto& p) { p.edge_shadow_px = -1; }},
      {"edge_shadow_px", [](auto& p) { p.edge_shadow_px = 17; }},
      {"edge_jump_m", [](auto& p) { p.edge_jump_m = 0.f; }},
  };
  for (const auto& [field, edit] : cases) {
    VirtualScanner::Parameters p;
    edit(p);
    VirtualScanner scanner;
    scanner.setInputMesh(box);
    scanner.setParameters(p);
    pcl::PointCloud<pcl::PointXYZ> cloud;
    try {
      scanner.scan(cloud);
      ADD_FAILURE() << "no error for " << field;
    }
    catch (const pcl_grasp::ParameterError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("VirtualScanner"), std::string::npos) << e.what();
    }
  }
}

TEST(VirtualScanner, MissingEmptyOrBrokenMeshIsAnInputError)
{
  VirtualScanner scanner;
  pcl::PointCloud<pcl::PointXYZ> cloud;
  EXPECT_THROW(scanner.scan(cloud), pcl_grasp::InputError);
  scanner.setInputMesh(share(TriangleMesh{}));
  EXPECT_THROW(scanner.scan(cloud), pcl_grasp::InputError);
  TriangleMesh broken = pcl_grasp::synthetic::makeBox(0.2f, 0.2f, 0.2f);
  broken.triangles.back()[2] = 8;
  scanner.setInputMesh(share(broken));
  EXPECT_THROW(scanner.scan(cloud), pcl_grasp::InputError);
}
