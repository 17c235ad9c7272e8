#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/segmentation/table_plane_segmentation.h>
#include <pcl_grasp/synthetic/household_objects.h>
#include <pcl_grasp/synthetic/primitives.h>

#include "synthetic_scene.h"

#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace
{
using pcl_grasp::TablePlane;
using Cloud = pcl::PointCloud<pcl::PointXYZRGBA>;
using Segmentation = pcl_grasp::TablePlaneSegmentation<pcl::PointXYZRGBA>;
using pcl_grasp_test::makeSyntheticScene;
using pcl_grasp_test::SceneObject;

double
angleDeg(const Eigen::Vector3f& a, const Eigen::Vector3f& b)
{
  return std::acos(std::clamp(double(a.normalized().dot(b.normalized())), -1.0, 1.0)) * 180.0 /
         M_PI;
}

std::vector<SceneObject>
twoObjects()
{
  return {{pcl_grasp::synthetic::makeObject("bottle"), {-0.15f, 0.05f}},
          {pcl_grasp::synthetic::makeObject("bowl"), {0.15f, -0.05f}}};
}

TablePlane
segment(const Cloud::ConstPtr& cloud, Segmentation::Parameters parameters = {})
{
  Segmentation segmentation;
  segmentation.setParameters(parameters);
  segmentation.setInputCloud(cloud);
  TablePlane table;
  segmentation.segment(table);
  return table;
}

TEST(TablePlaneSegmentation, FindsTheTableOfAnOrganizedFrame)
{
  const auto scene = makeSyntheticScene(twoObjects());
  const TablePlane table = segment(scene.cloud);
  ASSERT_TRUE(table.found) << table.problem;
  EXPECT_LT(angleDeg(table.normal(), scene.table_plane.head<3>()), 0.05);
  EXPECT_NEAR(table.coefficients[3], scene.table_plane[3], 1e-3);
  // Nearly every inlier is a table pixel (the others are the feet of the objects, within the
  // inlier distance of the table in the cells that straddle their outlines), and nearly every
  // visible table pixel is an inlier.
  std::size_t table_pixels = 0, table_inliers = 0;
  for (const int label : scene.labels)
    table_pixels += label == 0;
  for (const auto i : table.inliers)
    table_inliers += scene.labels[i] == 0;
  EXPECT_GT(table_inliers, 0.995 * table.inliers.size());
  EXPECT_GT(table_inliers, 0.9 * table_pixels);
  ASSERT_GE(table.hull.size(), 3u);
  for (const auto& vertex : table.hull)
    EXPECT_NEAR(table.height(vertex), 0.f, 1e-4f);
}

TEST(TablePlaneSegmentation, NormalPointsTowardsTheSensor)
{
  const auto scene = makeSyntheticScene(twoObjects());
  const TablePlane table = segment(scene.cloud);
  ASSERT_TRUE(table.found);
  EXPECT_GT(table.height(Eigen::Vector3f::Zero()), 0.5f);  // the camera is above the table
  for (const auto i : table.inliers)
    ASSERT_LE(std::abs(table.height((*scene.cloud)[i].getVector3fMap())), 0.02f);
}

TEST(TablePlaneSegmentation, UnorganizedCloudGivesTheSamePlane)
{
  const auto scene = makeSyntheticScene(twoObjects());
  auto unorganized = std::make_shared<Cloud>();
  for (const auto& p : *scene.cloud)
    if (p.getVector3fMap().allFinite())
      unorganized->push_back(p);
  Segmentation::Parameters parameters;
  parameters.expected_up = Eigen::Vector3f(0.f, -1.f, 0.f);
  const TablePlane table = segment(unorganized, parameters);
  ASSERT_TRUE(table.found) << table.problem;
  EXPECT_FALSE(unorganized->isOrganized());
  EXPECT_LT(angleDeg(table.normal(), scene.table_plane.head<3>()), 0.05);
  EXPECT_NEAR(table.coefficients[3], scene.table_plane[3], 1e-3);
}

TEST(TablePlaneSegmentation, ExpectedUpRejectsAWall)
{
  // A wall facing the camera and nothing else.
  pcl_grasp_test::SceneCamera camera;
  camera.eye = Eigen::Vector3f(0.f, -1.f, 0.3f);
  camera.target = Eigen::Vector3f(0.f, 0.f, 0.3f);
  auto wall_mesh = pcl_grasp::synthetic::makeBox(3.f, 0.02f, 3.f);
  wall_mesh.transform(Eigen::Affine3f(Eigen::Translation3f(0.f, 0.2f, -1.f)));
  // A table far below the view so that only the wall is seen.
  const auto scene = makeSyntheticScene({{wall_mesh, {0.f, 0.f}, 0.f, 0.f}}, camera,
                                        Eigen::Vector2f(0.01f, 0.01f));
  Segmentation::Parameters level;
  level.expected_up = Eigen::Vector3f(0.f, -1.f, 0.f);
  const TablePlane rejected = segment(scene.cloud, level);
  EXPECT_FALSE(rejected.found);
  EXPECT_NE(rejected.problem.find("none within 45 deg of the expected up"), std::string::npos)
      << rejected.problem;
  const TablePlane any = segment(scene.cloud);
  ASSERT_TRUE(any.found) << any.problem;
  EXPECT_LT(angleDeg(any.normal(), Eigen::Vector3f(0.f, 0.f, -1.f)), 1.0);
}

TEST(TablePlaneSegmentation, FrameOfNaNHasNoTable)
{
  auto cloud = std::make_shared<Cloud>(64, 48);
  for (auto& p : *cloud)
    p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
  cloud->is_dense = false;
  const TablePlane table = segment(cloud);
  EXPECT_FALSE(table.found);
  EXPECT_NE(table.problem.find("no planar region"), std::string::npos) << table.problem;
  EXPECT_TRUE(table.inliers.empty());
}

TEST(TablePlaneSegmentation, TooFewPointsHaveNoTable)
{
  auto cloud = std::make_shared<Cloud>();
  for (int i = 0; i < 100; ++i) {
    pcl::PointXYZRGBA p;
    p.x = 0.01f * (i % 10);
    p.y = 0.5f;
    p.z = 1.f + 0.01f * (i / 10);
    cloud->push_back(p);
  }
  const TablePlane table = segment(cloud);
  EXPECT_FALSE(table.found);
  EXPECT_NE(table.problem.find("under min_inliers"), std::string::npos) << table.problem;
}

TEST(TablePlaneSegmentation, PointsOnALineHaveNoHull)
{
  auto cloud = std::make_shared<Cloud>();
  for (int i = 0; i < 6000; ++i) {
    pcl::PointXYZRGBA p;
    p.x = 0.001f * i;
    p.y = 0.5f;
    p.z = 1.f;
    cloud->push_back(p);
  }
  const TablePlane table = segment(cloud);
  EXPECT_FALSE(table.found);
  EXPECT_FALSE(table.problem.empty());
}

TEST(TablePlaneSegmentation, RejectsBadParameters)
{
  Segmentation segmentation;
  Segmentation::Parameters p;
  p.pixel_step = 0;
  EXPECT_THROW(segmentation.setParameters(p), pcl_grasp::ParameterError);
  p = {};
  p.max_tilt_deg = 91.f;
  EXPECT_THROW(segmentation.setParameters(p), pcl_grasp::ParameterError);
  p = {};
  p.expected_up = Eigen::Vector3f::Zero();
  EXPECT_THROW(segmentation.setParameters(p), pcl_grasp::ParameterError);
  p = {};
  p.distance_threshold_m = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(segmentation.setParameters(p), pcl_grasp::ParameterError);
  TablePlane table;
  EXPECT_THROW(segmentation.segment(table), pcl_grasp::InputError);
}

}  // namespace
