#include "test_support.h"

#include <pcl_grasp/io/ply_writer.h>
#include <pcl_grasp/synthetic/primitives.h>

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

using pcl_grasp_test::appPath;
using pcl_grasp_test::runCommand;
using pcl_grasp_test::TempDir;

namespace
{
std::string
scan(const std::string& arguments, int& status)
{
  std::string output;
  status = runCommand(appPath("pcl_grasp_scan") + " " + arguments, output);
  return output;
}

/** A 0.2 x 0.1 x 0.3 m box written as PLY, moved off the Z axis and off the table, in the given
 * units per metre. */
std::string
writeBox(const TempDir& dir, float units_per_m = 1.f)
{
  auto box = pcl_grasp::synthetic::makeBox(0.2f * units_per_m, 0.1f * units_per_m,
                                           0.3f * units_per_m);
  box.transform(Eigen::Affine3f(
      Eigen::Translation3f(Eigen::Vector3f(0.5f, -0.25f, 0.4f) * units_per_m)));
  const std::string path = dir.file("box.ply");
  pcl_grasp::io::writePlyMesh(path, box);
  return path;
}

pcl::PointCloud<pcl::PointXYZ>
load(const std::string& path)
{
  pcl::PointCloud<pcl::PointXYZ> cloud;
  EXPECT_EQ(pcl::io::loadPCDFile(path, cloud), 0) << path;
  return cloud;
}

/** Distance from p to the surface of the 0.2 x 0.1 x 0.3 box centred on Z with its base on z = 0,
 * for points on or inside it. */
float
distanceToPlacedBox(const pcl::PointXYZ& p)
{
  return std::min({0.1f - std::abs(p.x), 0.05f - std::abs(p.y), p.z, 0.3f - p.z});
}
}  // namespace

TEST(ScanApp, FullSampleHasTheRequestedCountOnThePlacedBox)
{
  TempDir dir;
  const std::string mesh = writeBox(dir), out = dir.file("full.pcd");
  int status = -1;
  const std::string output = scan("'" + mesh + "' -o '" + out + "' --points 1234 --seed 5", status);
  ASSERT_EQ(status, 0) << output;
  EXPECT_NE(output.find("1234 points"), std::string::npos) << output;
  const auto cloud = load(out);
  ASSERT_EQ(cloud.size(), 1234u);
  for (const auto& p : cloud) {
    EXPECT_NEAR(distanceToPlacedBox(p), 0.f, 1e-5f);  // centred on Z, base on z = 0
    EXPECT_GE(distanceToPlacedBox(p), -1e-5f);
  }
}

TEST(ScanApp, UnitsScaleTheMeshToMetres)
{
  TempDir dir;
  const std::string mesh = writeBox(dir, 1000.f), out = dir.file("mm.pcd");
  int status = -1;
  const std::string output =
      scan("'" + mesh + "' -o '" + out + "' --points 500 --units mm", status);
  ASSERT_EQ(status, 0) << output;
  const auto cloud = load(out);
  ASSERT_EQ(cloud.size(), 500u);
  for (const auto& p : cloud)
    EXPECT_NEAR(distanceToPlacedBox(p), 0.f, 1e-5f);
}

TEST(ScanApp, ViewsWriteNumberedPartialCloudsWithTheirViewpoint)
{
  TempDir dir;
  const std::string mesh = writeBox(dir), out = dir.file("view.pcd");
  int status = -1;
  const std::string output =
      scan("'" + mesh + "' -o '" + out +
               "' --views 3 --seed 2 --distance-min 0.8 --distance-max 1.0 --width 320 "
               "--height 240 --fx 262.5 --fy 262.5",
           status);
  ASSERT_EQ(status, 0) << output;
  EXPECT_EQ(std::count(output.begin(), output.end(), '\n'), 3) << output;
  EXPECT_FALSE(std::filesystem::exists(out));
  for (const char* name : {"view_000.pcd", "view_001.pcd", "view_002.pcd"}) {
    const std::string path = dir.file(name);
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    EXPECT_NE(output.find(path), std::string::npos) << output;
    const auto cloud = load(path);
    EXPECT_GT(cloud.size(), 100u) << path;
    const Eigen::Vector3f target(0.f, 0.f, 0.15f);
    const float distance = (cloud.sensor_origin_.head<3>() - target).norm();
    EXPECT_GE(distance, 0.8f - 1e-4f) << path;
    EXPECT_LE(distance, 1.0f + 1e-4f) << path;
    for (const auto& p : cloud)
      EXPECT_NEAR(distanceToPlacedBox(p), 0.f, 1e-5f);
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("view_003.pcd")));
}

TEST(ScanApp, MissingMeshFailsWithOneLineNamingIt)
{
  TempDir dir;
  const std::string missing = dir.file("no_such_mesh.ply");
  int status = -1;
  const std::string output = scan("'" + missing + "' -o '" + dir.file("out.pcd") + "'", status);
  EXPECT_NE(status, 0);
  EXPECT_EQ(output.rfind("pcl_grasp_scan: error: ", 0), 0u) << output;
  EXPECT_NE(output.find(missing), std::string::npos) << output;
  EXPECT_EQ(std::count(output.begin(), output.end(), '\n'), 1) << output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("out.pcd")));
}

TEST(ScanApp, BadViewRangeIsAnErrorNamingTheOption)
{
  TempDir dir;
  const std::string mesh = writeBox(dir);
  int status = -1;
  const std::string output = scan("'" + mesh + "' -o '" + dir.file("v.pcd") +
                                      "' --views 2 --elevation-min 70 --elevation-max 20",
                                  status);
  EXPECT_NE(status, 0);
  EXPECT_NE(output.find("--elevation-min"), std::string::npos) << output;
}

TEST(ScanApp, MissingOutputFolderIsAnErrorNamingTheFolder)
{
  TempDir dir;
  const std::string mesh = writeBox(dir);
  const std::string folder = dir.file("no_such_folder");
  int status = -1;
  const std::string output = scan("'" + mesh + "' -o '" + folder + "/out.pcd'", status);
  EXPECT_NE(status, 0);
  EXPECT_NE(output.find("folder " + folder + " does not exist"), std::string::npos) << output;
  EXPECT_EQ(std::count(output.begin(), output.end(), '\n'), 1) << output;
}
