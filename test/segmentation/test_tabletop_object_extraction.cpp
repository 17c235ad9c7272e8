#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/segmentation/table_plane_segmentation.h>
#include <pcl_grasp/segmentation/tabletop_object_extraction.h>
#include <pcl_grasp/synthetic/household_objects.h>
#include <pcl_grasp/synthetic/primitives.h>

#include "synthetic_scene.h"

#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <map>
#include <set>

namespace
{
using pcl_grasp::TablePlane;
using pcl_grasp::TabletopObject;
using Cloud = pcl::PointCloud<pcl::PointXYZRGBA>;
using Extraction = pcl_grasp::TabletopObjectExtraction<pcl::PointXYZRGBA>;
using pcl_grasp_test::labelledPixels;
using pcl_grasp_test::makeSyntheticScene;
using pcl_grasp_test::SceneObject;
using pcl_grasp_test::SyntheticScene;

TablePlane
findTable(const Cloud::ConstPtr& cloud)
{
  pcl_grasp::TablePlaneSegmentation<pcl::PointXYZRGBA> segmentation;
  segmentation.setInputCloud(cloud);
  TablePlane table;
  segmentation.segment(table);
  return table;
}

std::vector<TabletopObject>
extract(const Cloud::ConstPtr& cloud, const TablePlane& table, Extraction::Parameters parameters = {})
{
  Extraction extraction;
  extraction.setParameters(parameters);
  extraction.setInputCloud(cloud);
  extraction.setTable(table);
  std::vector<TabletopObject> objects;
  extraction.segment(objects);
  return objects;
}

/** The label (1-based object) most of the object's pixels carry. */
int
majorityLabel(const SyntheticScene& scene, const TabletopObject& object)
{
  std::map<int, int> counts;
  for (const auto i : object.indices)
    ++counts[scene.labels[i]];
  return std::max_element(counts.begin(), counts.end(), [](const auto& a, const auto& b) {
           return a.second < b.second;
         })->first;
}

std::vector<SceneObject>
threeApart()
{
  return {{pcl_grasp::synthetic::makeObject("bottle"), {-0.2f, 0.05f}},
          {pcl_grasp::synthetic::makeObject("mug"), {0.f, -0.05f}, 0.7f},
          {pcl_grasp::synthetic::makeObject("bowl"), {0.22f, 0.05f}}};
}

TEST(TabletopObjectExtraction, EachObjectApartIsItsPixelsAboveTheTable)
{
  const auto scene = makeSyntheticScene(threeApart());
  const TablePlane table = findTable(scene.cloud);
  ASSERT_TRUE(table.found) << table.problem;
  // Every surface kept, even a single pixel: the objects are then exactly those of one Euclidean
  // clustering at cluster_tolerance_m.
  Extraction::Parameters parameters;
  parameters.min_surface_points = 1;
  const auto objects = extract(scene.cloud, table, parameters);
  ASSERT_EQ(objects.size(), 3u);
  std::set<int> labels;
  for (const auto& object : objects) {
    const int label = majorityLabel(scene, object);
    labels.insert(label);
    // Exactly the object's pixels above min_height (no noise: the fitted plane is the true one
    // to well under a millimetre, so only pixels within that of the limit could differ).
    const auto expected = labelledPixels(scene, label, parameters.min_height_m);
    std::vector<int> got(object.indices.begin(), object.indices.end());
    std::vector<int> differ;
    std::set_symmetric_difference(got.begin(), got.end(), expected.begin(), expected.end(),
                                  std::back_inserter(differ));
    for (const int i : differ) {
      const float h = table.height((*scene.cloud)[i].getVector3fMap());
      EXPECT_NEAR(h, parameters.min_height_m, 1e-3f) << "pixel " << i << " of object " << label;
    }
  }
  EXPECT_EQ(labels, (std::set<int>{1, 2, 3}));
  // Largest first.
  EXPECT_GE(objects[0].indices.size(), objects[1].indices.size());
  EXPECT_GE(objects[1].indices.size(), objects[2].indices.size());
}

TEST(TabletopObjectExtraction, ObjectDescriptionMatchesItsPoints)
{
  const auto scene = makeSyntheticScene(threeApart());
  const TablePlane table = findTable(scene.cloud);
  const auto objects = extract(scene.cloud, table);
  ASSERT_FALSE(objects.empty());
  for (const auto& object : objects) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    float top = -1.f;
    for (const auto i : object.indices) {
      const Eigen::Vector3f p = (*scene.cloud)[i].getVector3fMap();
      mean += p.cast<double>();
      top = std::max(top, table.height(p));
      pcl_grasp::OrientedBox grown = object.box;
      grown.half_extents.array() += 1e-4f;
      EXPECT_TRUE(grown.contains(p));
    }
    mean /= double(object.indices.size());
    EXPECT_LT((mean.cast<float>() - object.centroid).norm(), 1e-5f);
    EXPECT_NEAR(object.max_height_m, top, 1e-4f);
    EXPECT_LT((object.box.rotation.col(2) - table.normal()).norm(), 1e-5f);
  }
}

TEST(TabletopObjectExtraction, ToleranceDecidesWhetherNeighboursAreOne)
{
  // Two cans 2 cm apart.
  const std::vector<SceneObject> cans = {
      {pcl_grasp::synthetic::makeCylinder(0.035f, 0.12f), {-0.045f, 0.f}},
      {pcl_grasp::synthetic::makeCylinder(0.035f, 0.12f), {0.045f, 0.f}}};
  const auto scene = makeSyntheticScene(cans);
  const TablePlane table = findTable(scene.cloud);
  ASSERT_TRUE(table.found);
  Extraction::Parameters wide;
  wide.cluster_tolerance_m = 0.035f;
  EXPECT_EQ(extract(scene.cloud, table, wide).size(), 1u);
  Extraction::Parameters narrow;
  narrow.cluster_tolerance_m = 0.01f;
  EXPECT_EQ(extract(scene.cloud, table, narrow).size(), 2u);
}

TEST(TabletopObjectExtraction, PartsAtDifferentHeightsJoinAlongTheTable)
{
  // A box with another floating 6 cm above it: 6 cm apart in space, touching seen from above.
  const std::vector<SceneObject> objects = {
      {pcl_grasp::synthetic::makeBox(0.08f, 0.08f, 0.05f), {0.f, 0.f}},
      {pcl_grasp::synthetic::makeBox(0.08f, 0.08f, 0.05f), {0.f, 0.f}, 0.f, 0.11f}};
  const auto scene = makeSyntheticScene(objects);
  const TablePlane table = findTable(scene.cloud);
  ASSERT_TRUE(table.found);
  Extraction::Parameters parameters;
  parameters.min_cluster_points = 100;
  for (const bool organized : {true, false}) {
    SCOPED_TRACE(organized ? "organized" : "unorganized");
    auto cloud = scene.cloud;
    if (!organized) {
      auto flat = std::make_shared<Cloud>();
      for (const auto& p : *scene.cloud)
        if (p.getVector3fMap().allFinite())
          flat->push_back(p);
      cloud = flat;
    }
    parameters.measure_along_table = true;
    EXPECT_EQ(extract(cloud, table, parameters).size(), 1u);
    parameters.measure_along_table = false;
    EXPECT_EQ(extract(cloud, table, parameters).size(), 2u);
  }
}

TEST(TabletopObjectExtraction, OrganizedAndUnorganizedCloudsGiveTheSameObjects)
{
  const auto scene = makeSyntheticScene(threeApart());
  const TablePlane table = findTable(scene.cloud);
  auto unorganized = std::make_shared<Cloud>();
  std::vector<int> pixel_of;
  for (std::size_t i = 0; i < scene.cloud->size(); ++i)
    if ((*scene.cloud)[i].getVector3fMap().allFinite()) {
      unorganized->push_back((*scene.cloud)[i]);
      pixel_of.push_back(static_cast<int>(i));
    }
  Extraction::Parameters parameters;
  parameters.min_surface_points = 1;
  const auto organized_objects = extract(scene.cloud, table, parameters);
  const auto unorganized_objects = extract(unorganized, table, parameters);
  ASSERT_EQ(unorganized_objects.size(), organized_objects.size());
  for (std::size_t k = 0; k < organized_objects.size(); ++k) {
    std::vector<int> mapped;
    for (const auto i : unorganized_objects[k].indices)
      mapped.push_back(pixel_of[i]);
    std::sort(mapped.begin(), mapped.end());
    EXPECT_EQ(mapped, std::vector<int>(organized_objects[k].indices.begin(),
                                       organized_objects[k].indices.end()));
  }
}

TEST(TabletopObjectExtraction, OnlyWhatStandsOverTheTableWithinTheHeights)
{
  // One bottle on the table, one can beyond its edge (on nothing), one box floating 0.6 m up.
  const std::vector<SceneObject> objects = {
      {pcl_grasp::synthetic::makeObject("bottle"), {0.f, 0.f}},
      {pcl_grasp::synthetic::makeCylinder(0.035f, 0.12f), {0.f, 0.55f}, 0.f, -0.12f},
      {pcl_grasp::synthetic::makeBox(0.08f, 0.08f, 0.08f), {0.15f, 0.f}, 0.f, 0.6f}};
  pcl_grasp_test::SceneCamera camera;
  camera.eye = Eigen::Vector3f(0.f, -1.0f, 1.1f);
  camera.target = Eigen::Vector3f(0.f, 0.1f, 0.1f);
  const auto scene = makeSyntheticScene(objects, camera, Eigen::Vector2f(0.8f, 0.8f));
  const TablePlane table = findTable(scene.cloud);
  ASSERT_TRUE(table.found) << table.problem;
  ASSERT_GT(labelledPixels(scene, 2).size(), 100u) << "the can is in view";
  ASSERT_GT(labelledPixels(scene, 3).size(), 100u) << "the floating box is in view";
  Extraction::Parameters parameters;
  parameters.min_cluster_points = 100;
  const auto found = extract(scene.cloud, table, parameters);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(majorityLabel(scene, found[0]), 1);
}

TEST(TabletopObjectExtraction, ClusterSizeLimits)
{
  const auto scene = makeSyntheticScene(threeApart());
  const TablePlane table = findTable(scene.cloud);
  const auto all = extract(scene.cloud, table);
  ASSERT_EQ(all.size(), 3u);
  Extraction::Parameters parameters;
  parameters.min_cluster_points = all[1].indices.size();
  parameters.max_cluster_points = all[1].indices.size();
  const auto middle = extract(scene.cloud, table, parameters);
  ASSERT_EQ(middle.size(), 1u);
  EXPECT_EQ(middle[0].indices, all[1].indices);
}

TEST(TabletopObjectExtraction, EmptyTableGivesNoObjects)
{
  const auto scene = makeSyntheticScene({});
  const TablePlane table = findTable(scene.cloud);
  ASSERT_TRUE(table.found);
  Extraction extraction;
  extraction.setInputCloud(scene.cloud);
  extraction.setTable(table);
  std::vector<TabletopObject> objects(2);
  extraction.segment(objects);
  EXPECT_TRUE(objects.empty());
  EXPECT_TRUE(extraction.getAboveTableIndices().empty());
}

TEST(TabletopObjectExtraction, RejectsNoTableAndBadParameters)
{
  Extraction extraction;
  EXPECT_THROW(extraction.setTable(TablePlane{}), pcl_grasp::InputError);
  Extraction::Parameters p;
  p.max_height_m = p.min_height_m;
  EXPECT_THROW(extraction.setParameters(p), pcl_grasp::ParameterError);
  p = {};
  p.surface_tolerance_m = 2.f * p.cluster_tolerance_m;
  EXPECT_THROW(extraction.setParameters(p), pcl_grasp::ParameterError);
  p = {};
  p.max_cluster_points = p.min_cluster_points - 1;
  EXPECT_THROW(extraction.setParameters(p), pcl_grasp::ParameterError);
  std::vector<TabletopObject> objects;
  EXPECT_THROW(extraction.segment(objects), pcl_grasp::InputError);
}

TEST(TabletopObjectExtraction, CloserThanAgreesWithAPlainLoop)
{
  std::mt19937 random(5);
  std::uniform_real_distribution<float> coordinate(-0.2f, 0.2f);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Eigen::Vector3f> a(1 + trial % 17), b(1 + trial % 23);
    for (auto& p : a)
      p = Eigen::Vector3f(coordinate(random), coordinate(random), coordinate(random));
    for (auto& p : b)
      p = Eigen::Vector3f(coordinate(random), coordinate(random), coordinate(random)) +
          Eigen::Vector3f(0.1f, 0.f, 0.f);
    const float distance = 0.01f + 0.002f * (trial % 40);
    bool close = false;
    for (const auto& p : a)
      for (const auto& q : b)
        close = close || (p - q).norm() < distance;
    EXPECT_EQ(pcl_grasp::tabletop_detail::closerThan(a, b, distance), close) << "trial " << trial;
  }
}

}  // namespace
