#include "io_test_helpers.h"
#include "test_support.h"

#include <pcl_grasp/io/object_loader.h>
#include <pcl_grasp/io/ply_writer.h>
#include <pcl_grasp/synthetic/primitives.h>

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace pcl_grasp;
using namespace pcl_grasp_test;

namespace
{
constexpr float kSizeX = 0.04f, kSizeY = 0.06f, kSizeZ = 0.10f;  // metres

/** Writes the upright kSize box as a millimetre, +Y-up PLY, as real CAD exports arrive. */
std::string
writeMillimetreYUpBox(const TempDir& dir)
{
  TriangleMesh file = synthetic::makeBox(kSizeX, kSizeY, kSizeZ);
  for (auto& v : file.vertices)
    v = Eigen::Vector3f(v.x(), v.z(), -v.y()) * 1000.f;  // inverse of upAxisRotation("+Y")
  const std::string path = dir.file("box_mm_yup.ply");
  io::writePlyMesh(path, file);
  return path;
}

io::LoadOptions
millimetreYUp(std::size_t points, std::uint32_t seed)
{
  io::LoadOptions options;
  options.mesh_points = points;
  options.seed = seed;
  options.scale_to_m = io::parseUnitScale("mm");
  options.rotation = io::upAxisRotation("+Y");
  return options;
}

bool
onBoxSurface(const Eigen::Vector3f& p, float tolerance)
{
  const bool inside = std::abs(p.x()) <= 0.5f * kSizeX + tolerance &&
                      std::abs(p.y()) <= 0.5f * kSizeY + tolerance && p.z() >= -tolerance &&
                      p.z() <= kSizeZ + tolerance;
  const bool on_face = std::abs(std::abs(p.x()) - 0.5f * kSizeX) < tolerance ||
                       std::abs(std::abs(p.y()) - 0.5f * kSizeY) < tolerance ||
                       std::abs(p.z()) < tolerance || std::abs(p.z() - kSizeZ) < tolerance;
  return inside && on_face;
}
}  // namespace

TEST(ObjectLoader, BringsAMillimetreYUpBoxBackInMetresZUp)
{
  TempDir dir;
  const auto cloud =
      io::loadObject<pcl::PointXYZ>(writeMillimetreYUpBox(dir), millimetreYUp(3000, 1));
  ASSERT_EQ(cloud->size(), 3000u);
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e9f), hi = -lo;
  for (const auto& p : *cloud) {
    EXPECT_TRUE(onBoxSurface(p.getVector3fMap(), 1e-6f)) << p;
    lo = lo.cwiseMin(p.getVector3fMap());
    hi = hi.cwiseMax(p.getVector3fMap());
  }
  // 3000 points over the six faces reach within a few millimetres of every edge.
  const Eigen::Vector3f extent = hi - lo;
  EXPECT_NEAR(extent.x(), kSizeX, 0.004f);
  EXPECT_NEAR(extent.y(), kSizeY, 0.004f);
  EXPECT_NEAR(extent.z(), kSizeZ, 0.004f);
}

TEST(ObjectLoader, IsDeterministicForASeed)
{
  TempDir dir;
  const std::string path = writeMillimetreYUpBox(dir);
  const auto a = io::loadObject<pcl::PointXYZ>(path, millimetreYUp(500, 3));
  const auto b = io::loadObject<pcl::PointXYZ>(path, millimetreYUp(500, 3));
  const auto c = io::loadObject<pcl::PointXYZ>(path, millimetreYUp(500, 4));
  ASSERT_EQ(a->size(), b->size());
  std::size_t same_as_c = 0;
  for (std::size_t i = 0; i < a->size(); ++i) {
    EXPECT_EQ((*a)[i].getVector3fMap(), (*b)[i].getVector3fMap());
    same_as_c += (*a)[i].getVector3fMap() == (*c)[i].getVector3fMap();
  }
  EXPECT_LT(same_as_c, a->size());
}

TEST(ObjectLoader, HonoursMeshPointsAndFillsTheReport)
{
  TempDir dir;
  io::LoadReport report;
  const auto cloud =
      io::loadObject<pcl::PointXYZ>(writeMillimetreYUpBox(dir), millimetreYUp(1234, 0), &report);
  EXPECT_EQ(cloud->size(), 1234u);
  EXPECT_EQ(cloud->width, 1234u);
  EXPECT_EQ(cloud->height, 1u);
  EXPECT_EQ(report.format, io::FileFormat::ply);
  EXPECT_EQ(report.vertices, 8u);
  EXPECT_EQ(report.faces, 12u);
  EXPECT_EQ(report.points_out, 1234u);
  EXPECT_TRUE(report.was_mesh);
  EXPECT_EQ(report.dropped_non_finite, 0u);
}

TEST(ObjectLoader, GivesSampledBoxPointsOutwardNormals)
{
  TempDir dir;
  io::LoadReport report;
  const auto cloud =
      io::loadObject<pcl::PointNormal>(writeMillimetreYUpBox(dir), millimetreYUp(2000, 5), &report);
  EXPECT_TRUE(report.has_normals);
  const Eigen::Vector3f centre(0.f, 0.f, 0.5f * kSizeZ);
  for (const auto& p : *cloud) {
    const Eigen::Vector3f n = p.getNormalVector3fMap();
    EXPECT_NEAR(n.norm(), 1.f, 1e-5f);
    EXPECT_NEAR(n.cwiseAbs().maxCoeff(), 1.f, 1e-5f);  // a face normal of the box
    EXPECT_GT(n.dot(p.getVector3fMap() - centre), 0.f) << p;
  }
}

TEST(ObjectLoader, ReturnsAPointFileAsItsTransformedPointsAndNormals)
{
  TempDir dir;
  pcl::PointCloud<pcl::PointNormal> file;
  for (int i = 0; i < 4; ++i) {
    pcl::PointNormal p;
    p.getVector3fMap() = Eigen::Vector3f(static_cast<float>(i), 2.f, 3.f);
    p.getNormalVector3fMap() = Eigen::Vector3f(0.f, 1.f, 0.f);
    file.push_back(p);
  }
  const std::string path = dir.file("points.pcd");
  pcl::io::savePCDFileBinary(path, file);
  io::LoadOptions options;
  options.scale_to_m = 0.5;
  options.rotation = io::upAxisRotation("+Y");
  io::LoadReport report;
  const auto cloud = io::loadObject<pcl::PointNormal>(path, options, &report);
  ASSERT_EQ(cloud->size(), 4u);
  EXPECT_FALSE(report.was_mesh);
  EXPECT_TRUE(report.has_normals);
  for (int i = 0; i < 4; ++i) {
    // (x, y, z) -> 0.5 * (x, -z, y)
    EXPECT_TRUE((*cloud)[i].getVector3fMap().isApprox(Eigen::Vector3f(0.5f * i, -1.5f, 1.f)));
    EXPECT_TRUE((*cloud)[i].getNormalVector3fMap().isApprox(Eigen::Vector3f(0, 0, 1)));
  }
}

TEST(ObjectLoader, MapsAPcdViewpointToTheCloudsSensorPoseAsItMapsThePoints)
{
  TempDir dir;
  pcl::PointCloud<pcl::PointXYZ> file;
  file.push_back(pcl::PointXYZ(1.f, 2.f, 3.f));
  file.sensor_origin_ = Eigen::Vector4f(100.f, -200.f, 400.f, 0.f);  // millimetres, +Y up
  file.sensor_orientation_ = Eigen::Quaternionf(Eigen::AngleAxisf(0.5f, Eigen::Vector3f::UnitY()));
  const std::string path = dir.file("view.pcd");
  pcl::io::savePCDFileBinary(path, file);
  io::LoadOptions options;
  options.scale_to_m = 0.001;
  options.rotation = io::upAxisRotation("+Y");
  const auto cloud = io::loadObject<pcl::PointXYZ>(path, options);
  // (x, y, z) -> 0.001 * (x, -z, y), the camera with the points.
  EXPECT_TRUE(cloud->sensor_origin_.isApprox(Eigen::Vector4f(0.1f, -0.4f, -0.2f, 0.f), 1e-6f));
  const Eigen::Matrix3f expected = options.rotation * file.sensor_orientation_.toRotationMatrix();
  EXPECT_TRUE(cloud->sensor_orientation_.toRotationMatrix().isApprox(expected, 1e-5f));

  // And back through PCL's own writer and reader: the pose survives as PCL keeps it.
  const std::string again = dir.file("again.pcd");
  pcl::io::savePCDFileBinary(again, *cloud);
  pcl::PointCloud<pcl::PointXYZ> by_pcl;
  ASSERT_EQ(pcl::io::loadPCDFile(again, by_pcl), 0);
  EXPECT_TRUE(by_pcl.sensor_origin_.isApprox(cloud->sensor_origin_, 1e-6f));
  EXPECT_TRUE(by_pcl.sensor_orientation_.coeffs().isApprox(cloud->sensor_orientation_.coeffs(),
                                                           1e-5f));
}

TEST(ObjectLoader, LeavesTheSensorPoseAtPclsDefaultForAMesh)
{
  TempDir dir;
  const auto cloud = io::loadObject<pcl::PointXYZ>(writeMillimetreYUpBox(dir));
  EXPECT_TRUE(cloud->sensor_origin_.isZero(0.f));
  EXPECT_TRUE(cloud->sensor_orientation_.coeffs().isApprox(
      Eigen::Quaternionf::Identity().coeffs(), 0.f));
}

TEST(ObjectLoader, GivesNanNormalsToAPointFileWithoutNormals)
{
  TempDir dir;
  const std::string path = dir.file("points.obj");
  writeFile(path, "v 0 0 0\nv 1 0 0\n");
  io::LoadReport report;
  const auto cloud = io::loadObject<pcl::PointNormal>(path, {}, &report);
  ASSERT_EQ(cloud->size(), 2u);
  EXPECT_FALSE(report.has_normals);
  EXPECT_TRUE(std::isnan((*cloud)[0].normal_x));
}

TEST(ObjectLoader, CopiesThePointColoursOfAFile)
{
  TempDir dir;
  const std::string path = dir.file("coloured.ply");
  writeFile(path,
            "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
            "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
            "end_header\n0 0 0 10 20 30\n1 1 1 200 100 0\n");
  const auto cloud = io::loadObject<pcl::PointXYZRGB>(path);
  ASSERT_EQ(cloud->size(), 2u);
  EXPECT_EQ((*cloud)[1].r, 200);
  EXPECT_EQ((*cloud)[1].g, 100);
  EXPECT_EQ((*cloud)[1].b, 0);
}

TEST(ObjectLoader, InterpolatesVertexColoursOverSampledTriangles)
{
  TempDir dir;
  const std::string path = dir.file("red_green.obj");
  // Red at x = 0, green at x = 1: a sampled point's colour follows its x.
  writeFile(path, "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 1 1 0 0 1 0\nv 0 1 0 1 0 0\nf 1 2 3 4\n");
  io::LoadOptions options;
  options.mesh_points = 200;
  const auto cloud = io::loadObject<pcl::PointXYZRGB>(path, options);
  for (const auto& p : *cloud) {
    EXPECT_NEAR(p.r, 255.f * (1.f - p.x), 1.01f) << p;
    EXPECT_NEAR(p.g, 255.f * p.x, 1.01f) << p;
    EXPECT_EQ(p.b, 0);
  }
}

TEST(ObjectLoader, CountsDroppedNonFinitePoints)
{
  TempDir dir;
  const std::string path = dir.file("nan.obj");
  writeFile(path, "v 0 0 0\nv nan 0 0\nv 1 0 0\n");
  io::LoadReport report;
  const auto cloud = io::loadObject<pcl::PointXYZ>(path, {}, &report);
  EXPECT_EQ(cloud->size(), 2u);
  EXPECT_EQ(report.dropped_non_finite, 1u);
}

TEST(ObjectLoader, RejectsAMeshWithoutAreaNamingTheFile)
{
  TempDir dir;
  const std::string path = dir.file("flat.obj");
  writeFile(path, "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
  EXPECT_INPUT_ERROR(io::loadObject<pcl::PointXYZ>(path), path, "surface area is zero");
}

TEST(ObjectLoader, PassesReaderErrorsThrough)
{
  TempDir dir;
  const std::string path = dir.file("missing.stl");
  EXPECT_INPUT_ERROR(io::loadObject<pcl::PointXYZ>(path), path, "file not found");
}
