#include "test_support.h"

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/filters/filter_stages.h>
#include <pcl_grasp/pipeline/filter_stage_registry.h>
#include <pcl_grasp/pipeline/pipeline_config.h>

#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

using pcl_grasp::ConfigError;
using pcl_grasp::parsePipelineConfig;

namespace
{
/** The message of the ConfigError that parsing text throws ("" and a test failure if none). */
std::string
configErrorOf(const std::string& text, const std::string& source = "test.yaml")
{
  try {
    parsePipelineConfig(text, "/base", source);
  }
  catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ConfigError for:\n" << text;
  return "";
}

bool
contains(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}
}  // namespace

TEST(PipelineConfig, ParsesEveryKey)
{
  const auto config = parsePipelineConfig("filters:\n"
                                          "  - type: crop_box\n"
                                          "    name: table_top\n"
                                          "    min_m: [-0.5, -0.5, 0.01]\n"
                                          "    max_m: [0.5, 0.5, 1]\n"
                                          "  - type: voxel_grid\n"
                                          "    leaf_size_m: 0.004\n"
                                          "alignment:\n"
                                          "  up: [0, 1, 0]\n"
                                          "  normalize_yaw: false\n"
                                          "  centre: centroid\n"
                                          "signature: ours+esf\n"
                                          "model: bundles/default\n"
                                          "rejection_margin: -0.25\n"
                                          "grasp:\n"
                                          "  strategies:\n"
                                          "    mug: [hough_handle, bottle_side]\n"
                                          "  gripper:\n"
                                          "    max_opening: 0.1\n",
                                          "/configs", "good.yaml");
  ASSERT_EQ(config.filters.size(), 2u);
  EXPECT_EQ(config.filters[0].type, "crop_box");
  EXPECT_EQ(config.filters[0].name, "table_top");
  EXPECT_DOUBLE_EQ(config.filters[0].parameters["min_m"][2].as<double>(), 0.01);
  EXPECT_EQ(config.filters[1].type, "voxel_grid");
  EXPECT_EQ(config.filters[1].name, "voxel_grid");
  EXPECT_FLOAT_EQ(config.filters[1].parameters["leaf_size_m"].as<float>(), 0.004f);
  EXPECT_TRUE(config.alignment.up.isApprox(Eigen::Vector3f::UnitY()));
  EXPECT_FALSE(config.alignment.normalize_yaw);
  EXPECT_EQ(config.alignment.centre, pcl_grasp::UprightAlignmentParameters::Centre::centroid);
  EXPECT_EQ(config.signature, "ours+esf");
  EXPECT_EQ(config.model_folder, "/configs/bundles/default");
  ASSERT_TRUE(config.rejection_margin.has_value());
  EXPECT_DOUBLE_EQ(*config.rejection_margin, -0.25);
  const std::vector<std::string> mug = {"hough_handle", "bottle_side"};
  EXPECT_EQ(config.grasp_plan.strategies.at("mug"), mug);
  EXPECT_EQ(config.grasp_plan.strategies.at("bottle"),
            pcl_grasp::GraspPlan::defaults().strategies.at("bottle"));
  EXPECT_FLOAT_EQ(config.grasp_plan.gripper.max_opening, 0.1f);
  EXPECT_EQ(config.source, "good.yaml");
}

TEST(PipelineConfig, AbsentKeysKeepTheirDefaults)
{
  const auto config = parsePipelineConfig("signature: ours\n", "/base");
  EXPECT_TRUE(config.filters.empty());
  EXPECT_TRUE(config.alignment.up.isApprox(Eigen::Vector3f::UnitZ()));
  EXPECT_TRUE(config.alignment.normalize_yaw);
  EXPECT_TRUE(config.model_folder.empty());
  EXPECT_FALSE(config.rejection_margin.has_value());
  EXPECT_EQ(config.grasp_plan.strategies, pcl_grasp::GraspPlan::defaults().strategies);
  EXPECT_EQ(config.max_input_points, 10000000u);
}

TEST(PipelineConfig, MaxInputPointsIsRead)
{
  EXPECT_EQ(parsePipelineConfig("max_input_points: 1234\n", "/base").max_input_points, 1234u);
  EXPECT_EQ(parsePipelineConfig("max_input_points: 20000000000\n", "/base").max_input_points,
            20000000000u);
}

TEST(PipelineConfig, MaxInputPointsBelowOneOrNotAnIntegerIsAConfigError)
{
  EXPECT_EQ(configErrorOf("max_input_points: 0\n"),
            "test.yaml: top level: max_input_points: expected an integer >= 1, got '0'");
  EXPECT_EQ(configErrorOf("max_input_points: -5\n"),
            "test.yaml: top level: max_input_points: expected an integer >= 1, got '-5'");
  EXPECT_EQ(configErrorOf("max_input_points: 1.5\n"),
            "test.yaml: top level: max_input_points: expected an integer >= 1, got '1.5'");
  EXPECT_EQ(configErrorOf("max_input_points: [1]\n"),
            "test.yaml: top level: max_input_points: expected an integer >= 1, got a sequence "
            "or map");
}

TEST(PipelineConfig, ModelDotIsTheConfigFolder)
{
  EXPECT_EQ(parsePipelineConfig("model: .\n", "/a/b").model_folder, "/a/b");
  EXPECT_EQ(parsePipelineConfig("model: /abs/m\n", "/a/b").model_folder, "/abs/m");
}

TEST(PipelineConfig, UnknownTopLevelKeyIsNamedWithTheFile)
{
  const std::string message = configErrorOf("signatur: ours\n", "my.yaml");
  EXPECT_TRUE(contains(message, "my.yaml")) << message;
  EXPECT_TRUE(contains(message, "'signatur'")) << message;
  EXPECT_TRUE(contains(message, "signature")) << message;  // the known keys are listed
}

TEST(PipelineConfig, UnknownStageTypeListsTheRegisteredOnes)
{
  const std::string message = configErrorOf("filters:\n  - type: voxel_gird\n");
  EXPECT_TRUE(contains(message, "filters[0].type")) << message;
  EXPECT_TRUE(contains(message, "'voxel_gird'")) << message;
  for (const char* known : {"crop_box", "voxel_grid", "outlier_removal"})
    EXPECT_TRUE(contains(message, known)) << message;
}

TEST(PipelineConfig, WrongParameterTypeNamesTheKey)
{
  const std::string message =
      configErrorOf("filters:\n  - type: voxel_grid\n    leaf_size_m: fine\n");
  EXPECT_TRUE(contains(message, "test.yaml")) << message;
  EXPECT_TRUE(contains(message, "filters[0] (voxel_grid)")) << message;
  EXPECT_TRUE(contains(message, "leaf_size_m: expected a number, got 'fine'")) << message;
}

TEST(PipelineConfig, WrongTopLevelTypeNamesTheKey)
{
  const std::string message = configErrorOf("signature: [ours]\n");
  EXPECT_TRUE(contains(message, "signature: expected a string")) << message;
  const std::string alignment = configErrorOf("alignment:\n  normalize_yaw: maybe\n");
  EXPECT_TRUE(contains(alignment, "alignment: normalize_yaw: expected true or false")) << alignment;
}

TEST(PipelineConfig, MisspeltStageParameterIsAnError)
{
  const std::string message =
      configErrorOf("filters:\n  - type: voxel_grid\n    leaf_size: 0.01\n");
  EXPECT_TRUE(contains(message, "unknown key 'leaf_size'")) << message;
  EXPECT_TRUE(contains(message, "leaf_size_m")) << message;
}

TEST(PipelineConfig, ParameterOutOfRangeIsAConfigError)
{
  const std::string message =
      configErrorOf("filters:\n  - type: voxel_grid\n    leaf_size_m: -1\n");
  EXPECT_TRUE(contains(message, "leaf_size_m")) << message;
}

TEST(PipelineConfig, UnknownSignatureListsTheRegisteredOnes)
{
  const std::string message = configErrorOf("signature: ours+fpfh\n");
  EXPECT_TRUE(contains(message, "signature: unknown signature 'fpfh'")) << message;
  EXPECT_TRUE(contains(message, "esf")) << message;
}

TEST(PipelineConfig, UnknownGraspStrategyListsTheRegisteredOnes)
{
  const std::string message = configErrorOf("grasp:\n  strategies:\n    mug: [pinch]\n");
  EXPECT_TRUE(contains(message, "grasp: strategies.mug: unknown grasp estimator 'pinch'"))
      << message;
  EXPECT_TRUE(contains(message, "mug_handle")) << message;
}

TEST(PipelineConfig, BadGripperFieldIsNamed)
{
  const std::string message = configErrorOf("grasp:\n  gripper:\n    max_openin: 0.1\n");
  EXPECT_TRUE(contains(message, "gripper.unknown key 'max_openin'")) << message;
}

TEST(PipelineConfig, YamlSyntaxErrorGivesTheLine)
{
  const std::string message = configErrorOf("signature: ours\nfilters: [\n");
  EXPECT_TRUE(contains(message, "test.yaml: line ")) << message;
}

TEST(PipelineConfig, MissingFileIsNamed)
{
  try {
    pcl_grasp::loadPipelineConfig("/nonexistent/pipeline.yaml");
    FAIL() << "no ConfigError";
  }
  catch (const ConfigError& e) {
    EXPECT_TRUE(contains(e.what(), "/nonexistent/pipeline.yaml")) << e.what();
  }
}

// Found by scripts/bad_inputs.py: yaml-cpp's DeepRecursion says only "bad file".
TEST(PipelineConfig, DeeplyNestedYamlIsAConfigErrorThatSaysSo)
{
  const std::string deep = "filters: " + std::string(10000, '[') + std::string(10000, ']') + "\n";
  EXPECT_EQ(configErrorOf(deep), "test.yaml: line 1: nested too deeply (more than 499 levels)");
  // Under yaml-cpp's limit the document parses, and the nesting is an ordinary error.
  const std::string under = "filters: " + std::string(400, '[') + std::string(400, ']') + "\n";
  EXPECT_EQ(configErrorOf(under), "test.yaml: filters[0]: expected a map with a 'type'");
}

// Found by scripts/bad_inputs.py: a 10 MiB file took 6 s to parse and was accepted.
TEST(PipelineConfig, FileOverOneMebibyteIsRefusedBeforeParsing)
{
  pcl_grasp_test::TempDir dir;
  const std::string path = dir.file("big.yaml");
  std::string text = "signature: ours\n";
  text.append(pcl_grasp::kMaxPipelineConfigBytes + 1 - text.size(), '#');
  pcl_grasp_test::writeFile(path, text);
  try {
    pcl_grasp::loadPipelineConfig(path);
    ADD_FAILURE() << "no ConfigError";
  }
  catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              path + ": the pipeline configuration is 1048577 bytes, over the limit of 1048576");
  }
  text.pop_back();  // exactly the limit: read
  pcl_grasp_test::writeFile(path, text);
  EXPECT_EQ(pcl_grasp::loadPipelineConfig(path).signature, "ours");
}

TEST(PipelineConfig, LoadResolvesModelAgainstTheFilesFolder)
{
  pcl_grasp_test::TempDir dir;
  pcl_grasp_test::writeFile(dir.file("pipeline.yaml"), "model: bundle\n");
  const auto config = pcl_grasp::loadPipelineConfig(dir.file("pipeline.yaml"));
  EXPECT_EQ(config.model_folder, (dir.path() / "bundle").lexically_normal().string());
  EXPECT_EQ(config.source, dir.file("pipeline.yaml"));
}

TEST(PipelineConfig, RegisteredStageTypeCanBeNamed)
{
  pcl_grasp::registerFilterStage<pcl::PointXYZ>(
      "config_test_box", [](const std::string& name, const YAML::Node& node) {
        pcl_grasp::StageParameters p(node);
        pcl_grasp::CropBoxParameters box;
        box.max_m = p.get("max_m", box.max_m);
        p.finish();
        return pcl_grasp::makeCropBoxStage<pcl::PointXYZ>(box, name);
      });
  const auto config =
      parsePipelineConfig("filters:\n  - type: config_test_box\n    max_m: [1, 1, 2]\n", "/b");
  ASSERT_EQ(config.filters.size(), 1u);
  EXPECT_EQ(config.filters[0].type, "config_test_box");
  // Its own parameter checks run at parse time too.
  const std::string message =
      configErrorOf("filters:\n  - type: config_test_box\n    min_m: [0, 0, 0]\n");
  EXPECT_TRUE(contains(message, "unknown key 'min_m'")) << message;
}

TEST(PipelineConfig, ShippedDefaultConfigParses)
{
  const std::string path = pcl_grasp::defaultConfigPath();
  EXPECT_TRUE(std::filesystem::is_regular_file(path)) << path;
  EXPECT_EQ(std::filesystem::path(path).filename(), "pipeline.yaml");
  const auto config = pcl_grasp::loadPipelineConfig(std::string(PCL_GRASP_SOURCE_DIR) +
                                                    "/models/default/pipeline.yaml");
  EXPECT_EQ(config.signature, "ours+profile");
  ASSERT_EQ(config.filters.size(), 2u);
  EXPECT_EQ(config.filters[0].type, "voxel_grid");
  // The voxel-neighbour outlier removal on the voxel grid's own cells (issue 18: StatisticalOutlier
  // Removal was 22-27 of the 24-35 ms per real segment).
  EXPECT_EQ(config.filters[1].type, "voxel_neighbour_outlier_removal");
  EXPECT_EQ(config.filters[1].parameters["cell_size_m"].as<double>(),
            config.filters[0].parameters["leaf_size_m"].as<double>());
  EXPECT_GE(config.filters[1].parameters["min_block_points"].as<int>(), 2);
  EXPECT_EQ(config.model_folder, std::string(PCL_GRASP_SOURCE_DIR) + "/models/default");
}
