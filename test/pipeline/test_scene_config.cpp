#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/pipeline/pipeline_config.h>
#include <pcl_grasp/pipeline/scene_config.h>

#include <gtest/gtest.h>

#include <string>

namespace
{
using pcl_grasp::ConfigError;
using pcl_grasp::parsePipelineConfig;

const std::string kBase = "filters:\n"
                          "  - type: voxel_grid\n"
                          "    leaf_size_m: 0.003\n"
                          "  - type: outlier_removal\n"
                          "    mean_k: 10\n"
                          "signature: ours\n";

std::string
errorOf(const std::string& text)
{
  try {
    parsePipelineConfig(text, "/base", "test.yaml");
  }
  catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SceneConfig, NoSectionNoSceneConfig)
{
  EXPECT_FALSE(parsePipelineConfig(kBase, "/base").scene);
}

TEST(SceneConfig, EveryKeyIsRead)
{
  const auto config = parsePipelineConfig(
      kBase + "scene:\n"
              "  table: {up: [0, -1, 0], max_tilt_deg: 30, distance_threshold_m: 0.015,\n"
              "          min_inliers: 1000, pixel_step: 2, normal_tolerance_deg: 15}\n"
              "  objects: {min_height_m: 0.02, max_height_m: 0.4, cluster_tolerance_m: 0.02,\n"
              "            surface_tolerance_m: 0.005, min_cluster_points: 100,\n"
              "            max_cluster_points: 20000, max_objects: 5, measure_along_table: false}\n"
              "  collision: {enabled: false, tolerance_m: 0.002, min_points: 5, headroom_m: 0.1}\n"
              "  max_unorganized_points: 5000\n",
      "/base");
  ASSERT_TRUE(config.scene);
  const pcl_grasp::SceneConfig& scene = *config.scene;
  ASSERT_TRUE(scene.table.expected_up);
  EXPECT_TRUE(scene.table.expected_up->isApprox(Eigen::Vector3f(0.f, -1.f, 0.f)));
  EXPECT_EQ(scene.table.max_tilt_deg, 30.f);
  EXPECT_EQ(scene.table.distance_threshold_m, 0.015f);
  EXPECT_EQ(scene.table.min_inliers, 1000u);
  EXPECT_EQ(scene.table.pixel_step, 2);
  EXPECT_EQ(scene.table.normal_tolerance_deg, 15.f);
  EXPECT_EQ(scene.objects.min_height_m, 0.02f);
  EXPECT_EQ(scene.objects.max_height_m, 0.4f);
  EXPECT_EQ(scene.objects.cluster_tolerance_m, 0.02f);
  EXPECT_EQ(scene.objects.surface_tolerance_m, 0.005f);
  EXPECT_EQ(scene.objects.min_cluster_points, 100u);
  EXPECT_EQ(scene.objects.max_cluster_points, 20000u);
  EXPECT_EQ(scene.max_objects, 5u);
  EXPECT_FALSE(scene.objects.measure_along_table);
  EXPECT_FALSE(scene.check_collisions);
  EXPECT_EQ(scene.collision.tolerance, 0.002f);
  EXPECT_EQ(scene.collision.min_points, 5u);
  EXPECT_EQ(scene.obstacle_headroom_m, 0.1f);
  EXPECT_EQ(scene.max_unorganized_points, 5000u);
  EXPECT_FALSE(scene.object_pipeline);
}

TEST(SceneConfig, PipelineKeysReplaceTheFilesForTheObjects)
{
  const auto config = parsePipelineConfig(
      kBase + "model: m\n"
              "scene:\n"
              "  pipeline:\n"
              "    filters: [{type: voxel_grid, leaf_size_m: 0.005}]\n"
              "    grasp: {strategies: {mug: [mug_handle, bottle_side]}}\n",
      "/base", "test.yaml");
  ASSERT_TRUE(config.scene && config.scene->object_pipeline);
  const pcl_grasp::PipelineConfig& objects = *config.scene->object_pipeline;
  ASSERT_EQ(objects.filters.size(), 1u);
  EXPECT_EQ(objects.filters[0].type, "voxel_grid");
  EXPECT_EQ(objects.model_folder, "/base/m");  // kept from the file, resolved as the file's
  EXPECT_EQ(objects.grasp_plan.strategies.at("mug"),
            (std::vector<std::string>{"mug_handle", "bottle_side"}));
  EXPECT_FALSE(objects.scene);
  // The file's own pipeline is unchanged.
  EXPECT_EQ(config.filters.size(), 2u);
}

TEST(SceneConfig, SetModelFolderPointsTheObjectsPipelineAtTheSameBundle)
{
  auto config = parsePipelineConfig(kBase + "model: m\n"
                                            "scene:\n"
                                            "  pipeline:\n"
                                            "    filters: [{type: voxel_grid, leaf_size_m: 0.005}]\n",
                                    "/base", "test.yaml");
  const auto before = config.scene->object_pipeline;
  pcl_grasp::setModelFolder(config, "/other/bundle/../bundle");
  EXPECT_EQ(config.model_folder, "/other/bundle");
  ASSERT_TRUE(config.scene && config.scene->object_pipeline);
  EXPECT_EQ(config.scene->object_pipeline->model_folder, "/other/bundle");
  EXPECT_EQ(config.scene->object_pipeline->filters.size(), 1u);
  // A copy: a configuration shared with another user keeps its bundle.
  EXPECT_EQ(before->model_folder, "/base/m");

  auto plain = parsePipelineConfig(kBase, "/base");
  pcl_grasp::setModelFolder(plain, "/x/y");
  EXPECT_EQ(plain.model_folder, "/x/y");
}

TEST(SceneConfig, NoExpectedUpWithATilde)
{
  const auto config = parsePipelineConfig(kBase + "scene:\n  table: {up: ~}\n", "/base");
  ASSERT_TRUE(config.scene);
  EXPECT_FALSE(config.scene->table.expected_up);
}

TEST(SceneConfig, ErrorsNameTheFileAndTheKey)
{
  EXPECT_EQ(errorOf(kBase + "scene:\n  tabel: {}\n").rfind("test.yaml: scene: unknown key 'tabel'", 0),
            0u)
      << errorOf(kBase + "scene:\n  tabel: {}\n");
  EXPECT_NE(errorOf(kBase + "scene:\n  objects: {min_hieght_m: 1}\n")
                .find("objects.unknown key 'min_hieght_m'"),
            std::string::npos)
      << errorOf(kBase + "scene:\n  objects: {min_hieght_m: 1}\n");
  EXPECT_NE(errorOf(kBase + "scene:\n  table: {max_tilt_deg: 120}\n").find("max_tilt_deg (120)"),
            std::string::npos)
      << errorOf(kBase + "scene:\n  table: {max_tilt_deg: 120}\n");
  EXPECT_NE(errorOf(kBase + "scene:\n  objects: {max_objects: 0}\n").find("max_objects"),
            std::string::npos);
  EXPECT_NE(errorOf(kBase + "scene:\n  table: {up: [0, 0]}\n").find("up"), std::string::npos);
  EXPECT_NE(errorOf(kBase + "scene:\n  pipeline: [1]\n").find("pipeline: expected a map"),
            std::string::npos);
  // A scene inside the objects' pipeline is refused.
  EXPECT_NE(errorOf(kBase + "scene:\n  pipeline:\n    scene: {}\n").find("unknown key 'scene'"),
            std::string::npos)
      << errorOf(kBase + "scene:\n  pipeline:\n    scene: {}\n");
  EXPECT_NE(errorOf(kBase + "scene:\n  pipeline: {signature: nope}\n").find("nope"),
            std::string::npos);
}

TEST(SceneConfig, TheShippedConfigurationHasOne)
{
  const auto config = pcl_grasp::loadPipelineConfig(pcl_grasp::defaultConfigPath());
  ASSERT_TRUE(config.scene);
  ASSERT_TRUE(config.scene->table.expected_up);
  EXPECT_TRUE(config.scene->table.expected_up->isApprox(Eigen::Vector3f(0.f, -1.f, 0.f)));
  ASSERT_TRUE(config.scene->object_pipeline);
  // The frame's objects go through the filters the bundle was trained with.
  ASSERT_EQ(config.scene->object_pipeline->filters.size(), config.filters.size());
  for (std::size_t i = 0; i < config.filters.size(); ++i)
    EXPECT_EQ(config.scene->object_pipeline->filters[i].type, config.filters[i].type) << i;
  EXPECT_EQ(config.scene->object_pipeline->model_folder, config.model_folder);
}

}  // namespace
