#include <pcl_grasp/pipeline/result_json.h>

#include <gtest/gtest.h>

#include <string>

using pcl_grasp::PipelineResult;
using pcl_grasp::ResultJsonContext;
using pcl_grasp::SensorOriginSource;

namespace
{
PipelineResult
smallResult()
{
  PipelineResult result;
  result.label = "bottle";
  result.classes = {"bottle", "plate"};
  result.margins = {0.5, -1.25};
  result.has_grasp = true;
  result.grasp.position = Eigen::Vector3f(0.25f, -0.5f, 0.125f);
  result.grasp.frame =
      pcl_grasp::Grasp::makeFrame(Eigen::Vector3f::UnitX(), Eigen::Vector3f::UnitY());
  result.grasp.width = 0.0625f;
  result.grasp.score = 1.f;
  result.grasp.strategy = "bottle_side";
  result.sensor_origin = Eigen::Vector3f(-0.75f, 0.f, 0.5f);
  result.up = Eigen::Vector3f(0.f, -1.f, 0.f);
  result.timings_ms = {{"signature", 1.5}, {"total", 2.0}};
  result.warnings = {"a \"quoted\" warning"};
  result.input_points = 100;
  result.filtered_points = 90;
  return result;
}
}  // namespace

TEST(ResultJson, IsTheClassifyAppsLineKeyForKey)
{
  ResultJsonContext context;
  context.file = "view.pcd";
  context.sensor_origin_source = SensorOriginSource::file;
  EXPECT_EQ(pcl_grasp::resultJson(smallResult(), context),
            "{\"file\":\"view.pcd\",\"class\":\"bottle\",\"rejected\":false,"
            "\"margins\":{\"bottle\":0.5,\"plate\":-1.25},"
            "\"grasp\":{\"position\":[0.25,-0.5,0.125],\"approach\":[1,0,0],\"closing\":[0,1,0],"
            "\"width\":0.0625,\"score\":1,\"strategy\":\"bottle_side\",\"feasible\":true},"
            "\"sensor_origin\":[-0.75,0,0.5],\"sensor_origin_source\":\"file\",\"up\":[0,-1,0],"
            "\"timings_ms\":{\"signature\":1.5,\"total\":2},"
            "\"warnings\":[\"a \\\"quoted\\\" warning\"],\"points\":{\"input\":100,\"filtered\":90}}");
}

TEST(ResultJson, WritesNullForAMissingGraspOrSensorOriginAndOptionalKeysOnlyWhenSet)
{
  PipelineResult result = smallResult();
  result.has_grasp = false;
  result.sensor_origin.reset();
  result.probabilities = {0.75, 0.25};
  ResultJsonContext context;
  context.expected = "plate";
  const std::string json = pcl_grasp::resultJson(result, context);
  EXPECT_EQ(json.rfind("{\"expected\":\"plate\",\"class\":", 0), 0u) << json;
  EXPECT_NE(json.find("\"probabilities\":{\"bottle\":0.75,\"plate\":0.25}"), std::string::npos);
  EXPECT_NE(json.find("\"grasp\":null,\"sensor_origin\":null,\"sensor_origin_source\":\"none\""),
            std::string::npos);
  EXPECT_EQ(json.find("\"file\""), std::string::npos);
}
