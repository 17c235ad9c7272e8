#include "json_lines.h"

#include <pcl_grasp/pipeline/scene_result_json.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <gtest/gtest.h>

#include <sstream>

namespace
{
namespace pt = boost::property_tree;
using pcl_grasp_test::parseJson;

pcl_grasp::SceneResult
oneObject()
{
  pcl_grasp::SceneResult result;
  result.table.found = true;
  result.table.coefficients = Eigen::Vector4f(0.f, -0.8f, -0.6f, 0.59375f);
  result.table.inliers = {1, 2, 3};
  result.table.hull = {{0.f, 0.f, 1.f}, {1.f, 0.f, 1.f}, {0.f, 0.5f, 1.5f}};
  pcl_grasp::SceneObjectResult object;
  object.id = 0;
  object.segment.indices = {10, 11, 15};
  object.segment.centroid = Eigen::Vector3f(0.1f, 0.2f, 0.9f);
  object.segment.max_height_m = 0.125f;
  object.classified = true;
  object.result.label = "bottle";
  object.result.classes = {"bottle", "plate", "mug"};
  object.result.margins = {0.5, -0.25, -1.0};
  object.result.warnings = {"bottle_side: scene: the palm meets 4 points of object 1"};
  object.has_grasp = true;
  object.grasp.position = Eigen::Vector3f(0.1f, 0.2f, 0.85f);
  object.grasp.frame = pcl_grasp::Grasp::makeFrame(Eigen::Vector3f::UnitZ(), Eigen::Vector3f::UnitX());
  object.grasp.width = 0.0625f;
  object.grasp.strategy = "bottle_side";
  result.objects.push_back(object);
  pcl_grasp::SceneObjectResult failed;
  failed.id = 1;
  failed.segment.indices = {20};
  failed.error = "Pipeline: no points left";
  result.objects.push_back(failed);
  result.timings_ms = {{"table", 4.5}, {"total", 12.25}};
  result.warnings = {"17 objects on the table"};
  result.input_points = 307200;
  result.finite_points = 180000;
  result.organized = true;
  return result;
}

TEST(SceneResultJson, OneLineWithTheTableTheObjectsAndTheTimes)
{
  const std::string text = pcl_grasp::sceneResultJson(oneObject(), {"frame.pcd", false});
  EXPECT_EQ(text.find('\n'), std::string::npos);
  const pt::ptree tree = parseJson(text);
  EXPECT_EQ(tree.get<std::string>("file"), "frame.pcd");
  std::vector<float> c;
  for (const auto& item : tree.get_child("table.coefficients"))
    c.push_back(item.second.get_value<float>());
  EXPECT_EQ(c, (std::vector<float>{0.f, -0.8f, -0.6f, 0.59375f}));
  EXPECT_EQ(tree.get<int>("table.inliers"), 3);
  EXPECT_EQ(tree.get_child("table.hull").size(), 3u);
  const auto& objects = tree.get_child("objects");
  ASSERT_EQ(objects.size(), 2u);
  const pt::ptree& first = objects.begin()->second;
  EXPECT_EQ(first.get<int>("id"), 0);
  EXPECT_EQ(first.get<int>("points"), 3);
  EXPECT_FALSE(first.get_child_optional("indices"));
  EXPECT_EQ(first.get<std::string>("class"), "bottle");
  EXPECT_EQ(first.get<double>("margins.plate"), -0.25);
  EXPECT_EQ(first.get<float>("grasp.width"), 0.0625f);
  EXPECT_EQ(first.get<std::string>("grasp.strategy"), "bottle_side");
  EXPECT_EQ(first.get<bool>("grasp.feasible"), true);
  EXPECT_EQ(first.get<double>("height_m"), 0.125);
  EXPECT_EQ(first.get_child("warnings").size(), 1u);
  const pt::ptree& second = std::next(objects.begin())->second;
  EXPECT_EQ(second.get<std::string>("class"), "null");
  EXPECT_EQ(second.get<std::string>("grasp"), "null");
  EXPECT_EQ(second.get<std::string>("error"), "Pipeline: no points left");
  EXPECT_EQ(tree.get<double>("timings_ms.total"), 12.25);
  EXPECT_EQ(tree.get<int>("points.input"), 307200);
  EXPECT_EQ(tree.get<bool>("organized"), true);
  EXPECT_EQ(tree.get_child("warnings").size(), 1u);
}

TEST(SceneResultJson, IndicesOnRequestAndNullTableWithoutOne)
{
  pcl_grasp::SceneResult result = oneObject();
  const pt::ptree with = parseJson(pcl_grasp::sceneResultJson(result, {"", true}));
  std::vector<int> indices;
  for (const auto& item : with.get_child("objects").begin()->second.get_child("indices"))
    indices.push_back(item.second.get_value<int>());
  EXPECT_EQ(indices, (std::vector<int>{10, 11, 15}));
  EXPECT_FALSE(with.get_child_optional("file"));
  result.table = pcl_grasp::TablePlane{};
  result.objects.clear();
  const std::string text = pcl_grasp::sceneResultJson(result);
  EXPECT_NE(text.find("\"table\":null,\"objects\":[]"), std::string::npos) << text;
}

}  // namespace
