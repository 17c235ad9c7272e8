#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/pipeline/classify_scene.h>
#include <pcl_grasp/pipeline/scene_pipeline.h>
#include <pcl_grasp/synthetic/primitives.h>

#include "scene_test_helpers.h"

#include <pcl/common/transforms.h>
#include <pcl/io/pcd_io.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace
{
using pcl_grasp::SceneResult;
using Cloud = pcl::PointCloud<pcl::PointXYZRGBA>;
using ScenePipeline = pcl_grasp::ScenePipeline<pcl::PointXYZRGBA>;
using pcl_grasp_test::exactSceneConfig;
using pcl_grasp_test::labelledPixels;
using pcl_grasp_test::smallObjectPipeline;
using pcl_grasp_test::threeObjectScene;

double
angleDeg(const Eigen::Vector3f& a, const Eigen::Vector3f& b)
{
  return std::acos(std::clamp(double(a.normalized().dot(b.normalized())), -1.0, 1.0)) * 180.0 /
         M_PI;
}

int
labelOf(const pcl_grasp_test::SyntheticScene& scene, const pcl_grasp::SceneObjectResult& object)
{
  std::map<int, int> counts;
  for (const auto i : object.segment.indices)
    ++counts[scene.labels[i]];
  return std::max_element(counts.begin(), counts.end(),
                          [](const auto& a, const auto& b) { return a.second < b.second; })
      ->first;
}

TEST(ScenePipeline, EveryObjectOfTheFrameWithItsPixelsClassAndGrasp)
{
  const auto& scene = threeObjectScene();
  ScenePipeline pipeline(exactSceneConfig(), smallObjectPipeline());
  const SceneResult result = pipeline.run(scene.cloud);
  ASSERT_TRUE(result.table.found) << result.table.problem;
  EXPECT_LT(angleDeg(result.table.normal(), scene.table_plane.head<3>()), 0.05);
  EXPECT_TRUE(result.organized);
  EXPECT_TRUE(result.warnings.empty());
  ASSERT_EQ(result.objects.size(), 3u);
  std::set<int> labels;
  for (const auto& object : result.objects) {
    const int label = labelOf(scene, object);
    labels.insert(label);
    // Its pixels: those of its label above the extraction's min height (to the fitted plane's
    // precision: pixels within 1 mm of the limit may differ).
    const auto expected =
        labelledPixels(scene, label, pipeline.getSceneConfig().objects.min_height_m);
    std::vector<int> got(object.segment.indices.begin(), object.segment.indices.end()), differ;
    std::set_symmetric_difference(got.begin(), got.end(), expected.begin(), expected.end(),
                                  std::back_inserter(differ));
    EXPECT_LT(differ.size(), expected.size() / 200 + 2) << "object " << label;
    ASSERT_TRUE(object.classified) << object.error;
    // The table frame: +Z the table's normal, the camera on -X.
    EXPECT_LT((object.frame.to_cloud.linear().col(2) - result.table.normal()).norm(), 1e-5f);
    EXPECT_LT(object.frame.sensor.x(), 0.f);
    EXPECT_NEAR(object.frame.sensor.y(), 0.f, 1e-4f);
    // The grasp is the table-frame grasp mapped to the camera frame, near the object.
    ASSERT_TRUE(object.has_grasp);
    EXPECT_TRUE(object.grasp.position.isApprox(object.frame.to_cloud * object.result.grasp.position,
                                               1e-5f));
    pcl_grasp::OrientedBox grown = object.segment.box;
    grown.half_extents.array() += 0.03f;
    EXPECT_TRUE(grown.contains(object.grasp.position)) << "object " << label;
  }
  EXPECT_EQ(labels, (std::set<int>{1, 2, 3}));
  EXPECT_GT(result.timing("total"), 0.0);
  for (const char* stage : {"table", "objects", "obstacles", "classify"})
    EXPECT_GE(result.timing(stage), 0.0) << stage;
}

TEST(ScenePipeline, GraspsClearTheTableAndTheNeighbours)
{
  const auto& scene = threeObjectScene();
  ScenePipeline pipeline(exactSceneConfig(), smallObjectPipeline());
  const SceneResult result = pipeline.run(scene.cloud);
  ASSERT_EQ(result.objects.size(), 3u);
  // A check built from the true labels: the table's true plane, the other objects' pixels.
  for (const auto& object : result.objects) {
    if (!object.has_grasp || !object.grasp.feasible)
      continue;
    const int label = labelOf(scene, object);
    auto points = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    for (std::size_t i = 0; i < scene.labels.size(); ++i)
      if (scene.labels[i] > 0 && scene.labels[i] != label) {
        pcl::PointXYZ p;
        p.getVector3fMap() = (*scene.cloud)[i].getVector3fMap();
        points->push_back(p);
      }
    pcl_grasp::SceneCollisionCheck check;
    check.setObstacles(points);
    check.setSupportPlane(scene.table_plane);
    EXPECT_FALSE(check.check(object.grasp).collides)
        << "object " << label << ": " << check.check(object.grasp).describe();
  }
}

TEST(ScenePipeline, ANeighbourInTheWayTurnsTheGrasp)
{
  // A low box in front of the bottle, off to one side, on the camera's side: the side grasp from
  // the camera would sweep the palm through it.
  const auto bottle = pcl_grasp_test::bottleMesh();
  const auto box = pcl_grasp::synthetic::makeBox(0.06f, 0.03f, 0.14f);
  const auto scene = pcl_grasp_test::makeSyntheticScene(
      {{bottle, {0.f, 0.f}}, {box, {0.05f, -0.1f}}});
  pcl_grasp::SceneConfig config = exactSceneConfig();
  config.objects.cluster_tolerance_m = 0.015f;
  config.objects.min_cluster_points = 100;
  ScenePipeline pipeline(config, smallObjectPipeline());
  const SceneResult result = pipeline.run(scene.cloud);
  ASSERT_EQ(result.objects.size(), 2u);
  const auto& object = labelOf(scene, result.objects[0]) == 1 ? result.objects[0]
                                                              : result.objects[1];
  ASSERT_TRUE(object.has_grasp);
  bool rejected = false;
  for (const auto& warning : object.result.warnings)
    rejected = rejected || warning.find(": scene: ") != std::string::npos;
  EXPECT_TRUE(rejected) << "the first candidate should meet the box";

  // Whatever it chose clears the box's true pixels.
  auto points = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (std::size_t i = 0; i < scene.labels.size(); ++i)
    if (scene.labels[i] == 2) {
      pcl::PointXYZ p;
      p.getVector3fMap() = (*scene.cloud)[i].getVector3fMap();
      points->push_back(p);
    }
  pcl_grasp::SceneCollisionCheck check;
  check.setObstacles(points);
  check.setSupportPlane(scene.table_plane);
  if (object.grasp.feasible)
    EXPECT_FALSE(check.check(object.grasp).collides) << check.check(object.grasp).describe();
  // Without the check, the grasp comes straight from the camera into the box.
  pcl_grasp::SceneConfig unchecked = config;
  unchecked.check_collisions = false;
  ScenePipeline blind(unchecked, smallObjectPipeline());
  const SceneResult naive = blind.run(scene.cloud);
  for (const auto& o : naive.objects)
    if (labelOf(scene, o) == 1 && o.has_grasp)
      EXPECT_TRUE(check.check(o.grasp).collides);
}

TEST(ScenePipeline, AnotherFrameGivesTheSameObjectsAndGraspsMapped)
{
  // The same frame in a world frame: points moved, the camera at its sensor_origin_.
  const auto& scene = threeObjectScene();
  ScenePipeline pipeline(exactSceneConfig(), smallObjectPipeline());
  const SceneResult in_camera = pipeline.run(scene.cloud);
  const Eigen::Isometry3f camera_to_world = scene.world_to_camera.inverse();
  auto moved = std::make_shared<Cloud>();
  pcl::transformPointCloud(*scene.cloud, *moved, Eigen::Affine3f(camera_to_world.matrix()));
  moved->sensor_origin_.head<3>() = camera_to_world.translation();
  moved->sensor_orientation_ = Eigen::Quaternionf(camera_to_world.linear());
  const SceneResult in_world = pipeline.run(moved);
  ASSERT_EQ(in_world.objects.size(), in_camera.objects.size());
  for (std::size_t k = 0; k < in_world.objects.size(); ++k) {
    EXPECT_EQ(in_world.objects[k].segment.indices, in_camera.objects[k].segment.indices);
    EXPECT_EQ(in_world.objects[k].result.label, in_camera.objects[k].result.label);
    ASSERT_EQ(in_world.objects[k].has_grasp, in_camera.objects[k].has_grasp);
    if (in_world.objects[k].has_grasp)
      EXPECT_LT((in_world.objects[k].grasp.position -
                 camera_to_world * in_camera.objects[k].grasp.position)
                    .norm(),
                0.003f);
  }
}

TEST(ScenePipeline, NoTableNoObjectsAndTooManyAreResultsNotErrors)
{
  ScenePipeline pipeline(exactSceneConfig(), smallObjectPipeline());
  auto nan = std::make_shared<Cloud>(64, 48);
  for (auto& p : *nan)
    p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
  SceneResult result = pipeline.run(nan);
  EXPECT_FALSE(result.table.found);
  EXPECT_TRUE(result.objects.empty());
  ASSERT_EQ(result.warnings.size(), 1u);
  EXPECT_EQ(result.warnings[0], "no table: the frame has no finite point");

  const auto empty_table = pcl_grasp_test::makeSyntheticScene({});
  result = pipeline.run(empty_table.cloud);
  EXPECT_TRUE(result.table.found);
  EXPECT_TRUE(result.objects.empty());
  ASSERT_EQ(result.warnings.size(), 1u);
  EXPECT_EQ(result.warnings[0].rfind("no object on the table", 0), 0u) << result.warnings[0];

  pcl_grasp::SceneConfig two = exactSceneConfig();
  two.max_objects = 2;
  pipeline.setSceneConfig(two);
  result = pipeline.run(threeObjectScene().cloud);
  EXPECT_EQ(result.objects.size(), 2u);
  ASSERT_EQ(result.warnings.size(), 1u);
  EXPECT_NE(result.warnings[0].find("3 objects on the table; the 2 largest classified"),
            std::string::npos)
      << result.warnings[0];
}

TEST(ScenePipeline, BadFramesAreInputErrors)
{
  pcl_grasp::SceneConfig config = exactSceneConfig();
  config.max_unorganized_points = 1000;
  ScenePipeline pipeline(config, smallObjectPipeline());
  EXPECT_THROW(pipeline.run(nullptr), pcl_grasp::InputError);
  EXPECT_THROW(pipeline.run(std::make_shared<Cloud>()), pcl_grasp::InputError);
  auto unorganized = std::make_shared<Cloud>();
  unorganized->resize(1001);
  try {
    pipeline.run(unorganized);
    FAIL() << "no error";
  }
  catch (const pcl_grasp::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("over scene max_unorganized_points = 1000"),
              std::string::npos)
        << e.what();
  }
  auto far = std::make_shared<Cloud>(*threeObjectScene().cloud);
  (*far)[100].x = 1e7f;
  (*far)[100].y = (*far)[100].z = 1.f;
  EXPECT_THROW(pipeline.run(far), pcl_grasp::InputError);
  pcl_grasp::SceneConfig bad;
  bad.max_objects = 0;
  EXPECT_THROW(pipeline.setSceneConfig(bad), pcl_grasp::ParameterError);
  EXPECT_THROW(ScenePipeline(exactSceneConfig(), nullptr), pcl_grasp::ParameterError);
  // A failed run leaves the object pipeline without a scene.
  EXPECT_FALSE(pipeline.getObjectPipeline()->getGraspScene());
}

TEST(ClassifyScene, FacadeGivesTheObjectsOfACloudAndOfAFile)
{
  auto scene_pipeline = std::make_shared<ScenePipeline>(exactSceneConfig(), smallObjectPipeline());
  pcl_grasp::ClassifyScene classify(scene_pipeline);
  EXPECT_THROW(classify.getObjects(), pcl_grasp::InputError);
  classify.setScene(threeObjectScene().cloud);
  EXPECT_EQ(classify.getObjects().size(), 3u);
  EXPECT_TRUE(classify.getTable().found);
  pcl_grasp_test::TempDir dir;
  const std::string file = dir.file("frame.pcd");
  ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed(file, *threeObjectScene().cloud), 0);
  classify.setScene(file);
  ASSERT_EQ(classify.getObjects().size(), 3u);
  EXPECT_EQ(classify.getObjects()[0].segment.indices,
            classify.getResult().objects[0].segment.indices);
  EXPECT_THROW(classify.setScene(dir.file("missing.pcd")), pcl_grasp::InputError);
  EXPECT_THROW(pcl_grasp::ClassifyScene(std::shared_ptr<ScenePipeline>()),
               pcl_grasp::ParameterError);
}

}  // namespace
