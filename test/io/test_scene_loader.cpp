#include "test_support.h"

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/io/pcd_reader.h>
#include <pcl_grasp/io/scene_loader.h>

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace
{
using pcl_grasp_test::TempDir;

/** A 64 x 48 organized frame with labels: NaN every 7th pixel, colours and labels from the
 * pixel's position, a camera pose. Values with few binary digits (exact in ascii too). */
pcl::PointCloud<pcl::PointXYZRGBL>
labelledFrame()
{
  pcl::PointCloud<pcl::PointXYZRGBL> cloud(64, 48);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    auto& p = cloud[i];
    const int u = static_cast<int>(i % 64), v = static_cast<int>(i / 64);
    if (i % 7 == 3)
      p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
    else {
      p.x = 0.015625f * (u - 32);
      p.y = 0.015625f * (v - 24);
      p.z = 1.f + 0.0078125f * u;
    }
    p.r = static_cast<std::uint8_t>(4 * u);
    p.g = static_cast<std::uint8_t>(5 * v);
    p.b = 7;
    p.a = 255;
    p.label = static_cast<std::uint32_t>(u < 32 ? 1 : 20 + (v % 3));
  }
  cloud.is_dense = false;
  cloud.sensor_origin_ = Eigen::Vector4f(0.5f, -0.25f, 2.f, 0.f);
  cloud.sensor_orientation_ = Eigen::Quaternionf(Eigen::AngleAxisf(0.5f, Eigen::Vector3f::UnitX()));
  return cloud;
}

void
expectSameFrame(const pcl::PointCloud<pcl::PointXYZRGBA>& loaded,
                const pcl::PointCloud<pcl::PointXYZRGBL>& saved)
{
  ASSERT_EQ(loaded.width, saved.width);
  ASSERT_EQ(loaded.height, saved.height);
  ASSERT_EQ(loaded.size(), saved.size());
  EXPECT_FALSE(loaded.is_dense);
  for (std::size_t i = 0; i < saved.size(); ++i) {
    const auto& a = loaded[i];
    const auto& b = saved[i];
    if (std::isnan(b.x)) {
      ASSERT_TRUE(std::isnan(a.x) && std::isnan(a.y) && std::isnan(a.z)) << i;
    }
    else {
      ASSERT_EQ(a.x, b.x) << i;
      ASSERT_EQ(a.y, b.y) << i;
      ASSERT_EQ(a.z, b.z) << i;
    }
    ASSERT_EQ(a.r, b.r) << i;
    ASSERT_EQ(a.g, b.g) << i;
    ASSERT_EQ(a.b, b.b) << i;
  }
  EXPECT_TRUE(loaded.sensor_origin_.head<3>().isApprox(saved.sensor_origin_.head<3>(), 1e-6f));
  EXPECT_TRUE(loaded.sensor_orientation_.isApprox(saved.sensor_orientation_, 1e-5f));
}

TEST(SceneLoader, KeepsTheLayoutNaNColoursAndViewpointOfEveryEncoding)
{
  TempDir dir;
  const auto saved = labelledFrame();
  for (int encoding = 0; encoding < 3; ++encoding) {
    const std::string path = dir.file("frame" + std::to_string(encoding) + ".pcd");
    if (encoding == 2)
      ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed(path, saved), 0);
    else
      ASSERT_EQ(pcl::io::savePCDFile(path, saved, encoding == 1), 0);
    pcl_grasp::io::SceneLoadReport report;
    const auto loaded = pcl_grasp::io::loadScene(path, {}, &report);
    SCOPED_TRACE("encoding " + std::to_string(encoding));
    expectSameFrame(*loaded, saved);
    EXPECT_TRUE(report.organized);
    EXPECT_TRUE(report.has_colour);
    EXPECT_TRUE(report.has_viewpoint);
    EXPECT_EQ(report.points, saved.size());
    EXPECT_EQ(report.finite_points, saved.size() - (saved.size() + 3) / 7);
    // The labels, for evaluation.
    const auto labels = pcl_grasp::io::loadSceneLabels(path);
    ASSERT_EQ(labels.size(), saved.size());
    for (std::size_t i = 0; i < saved.size(); ++i)
      ASSERT_EQ(labels[i], saved[i].label) << i;
  }
}

TEST(SceneLoader, LargeCompressedFramesStreamTheSameValues)
{
  // Over the reader's 2 MiB buffer: the streamed path, as for the real 640 x 480 frames.
  TempDir dir;
  pcl::PointCloud<pcl::PointXYZRGBL> cloud(640, 480);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    auto& p = cloud[i];
    p.x = 0.001f * static_cast<float>(i % 640);
    p.y = 0.001f * static_cast<float>(i / 640);
    p.z = i % 11 == 0 ? std::numeric_limits<float>::quiet_NaN() : 1.f;
    p.rgba = 0xff000000u | static_cast<std::uint32_t>(i * 2654435761u & 0xffffffu);
    p.label = static_cast<std::uint32_t>(i % 97);
  }
  const std::string path = dir.file("large.pcd");
  ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed(path, cloud), 0);
  const auto loaded = pcl_grasp::io::loadScene(path);
  ASSERT_EQ(loaded->width, 640u);
  ASSERT_EQ(loaded->height, 480u);
  const auto labels = pcl_grasp::io::loadSceneLabels(path);
  for (std::size_t i = 0; i < cloud.size(); i += 13) {
    ASSERT_EQ(std::isnan((*loaded)[i].z), std::isnan(cloud[i].z)) << i;
    if (!std::isnan(cloud[i].z))
      ASSERT_EQ((*loaded)[i].x, cloud[i].x) << i;
    ASSERT_EQ((*loaded)[i].r, cloud[i].r) << i;
    ASSERT_EQ(labels[i], cloud[i].label) << i;
  }
}

TEST(SceneLoader, AFrameOfOnlyNaNIsValidAndAnUnorganizedOneStaysUnorganized)
{
  TempDir dir;
  pcl::PointCloud<pcl::PointXYZ> nan(16, 12);
  for (auto& p : nan)
    p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
  nan.is_dense = false;
  ASSERT_EQ(pcl::io::savePCDFileBinary(dir.file("nan.pcd"), nan), 0);
  pcl_grasp::io::SceneLoadReport report;
  const auto loaded = pcl_grasp::io::loadScene(dir.file("nan.pcd"), {}, &report);
  EXPECT_EQ(loaded->width, 16u);
  EXPECT_EQ(loaded->height, 12u);
  EXPECT_EQ(report.finite_points, 0u);
  EXPECT_FALSE(report.has_colour);
  EXPECT_THROW(pcl_grasp::io::loadSceneLabels(dir.file("nan.pcd")), pcl_grasp::InputError);

  pcl::PointCloud<pcl::PointXYZ> line;
  for (int i = 0; i < 10; ++i)
    line.push_back(pcl::PointXYZ(0.1f * i, 0.f, 1.f));
  ASSERT_EQ(pcl::io::savePCDFileBinary(dir.file("line.pcd"), line), 0);
  const auto unorganized = pcl_grasp::io::loadScene(dir.file("line.pcd"), {}, &report);
  EXPECT_FALSE(report.organized);
  EXPECT_EQ(unorganized->height, 1u);
  EXPECT_EQ(unorganized->size(), 10u);
}

TEST(SceneLoader, MeshesAndBrokenFilesAreInputErrors)
{
  TempDir dir;
  pcl_grasp_test::writeFile(dir.file("mesh.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_THROW(pcl_grasp::io::loadScene(dir.file("mesh.off")), pcl_grasp::InputError);
  pcl_grasp_test::writeFile(dir.file("broken.pcd"),
                            "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                            "WIDTH 4\nHEIGHT 2\nPOINTS 8\nDATA binary\nshort");
  try {
    pcl_grasp::io::loadScene(dir.file("broken.pcd"));
    FAIL() << "no error";
  }
  catch (const pcl_grasp::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(dir.file("broken.pcd") + ": ", 0), 0u) << e.what();
  }
  EXPECT_THROW(pcl_grasp::io::loadScene(dir.file("missing.pcd")), pcl_grasp::InputError);
}

TEST(OrganizedPcdReader, KeepsNaNWhereReadPcdDropsThem)
{
  const std::string text = "VERSION 0.7\nFIELDS x y z label\nSIZE 4 4 4 4\nTYPE F F F U\n"
                           "COUNT 1 1 1 1\nWIDTH 2\nHEIGHT 2\nPOINTS 4\nDATA ascii\n"
                           "0 0 1 1\nnan nan nan 0\n1 0 1 20\n1 1 1 31\n";
  const auto organized = pcl_grasp::io::readOrganizedPcd(text, "frame");
  EXPECT_EQ(organized.points.size(), 4u);
  EXPECT_EQ(organized.width, 2u);
  EXPECT_EQ(organized.height, 2u);
  EXPECT_TRUE(std::isnan(organized.points[1].x()));
  EXPECT_EQ(organized.dropped_non_finite, 1u);
  EXPECT_EQ(organized.labels, (std::vector<std::uint32_t>{1, 0, 20, 31}));
  const auto plain = pcl_grasp::io::readPcd(text, "frame");
  EXPECT_EQ(plain.points.size(), 3u);
  EXPECT_TRUE(plain.labels.empty());
}

}  // namespace
