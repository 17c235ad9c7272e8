#include <pcl_grasp/classifiers/feature_table.h>
#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/filters/filter_stages.h>
#include <pcl_grasp/filters/mesh_sampler.h>
#include <pcl_grasp/synthetic/household_objects.h>

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace
{
pcl::PointCloud<pcl::PointXYZ>
sampledMug()
{
  pcl_grasp::MeshSampler sampler;
  sampler.setInputMesh(
      std::make_shared<const pcl_grasp::TriangleMesh>(pcl_grasp::synthetic::makeObject("mug")));
  sampler.setParameters({4000, 3});
  pcl::PointCloud<pcl::PointXYZ> cloud;
  sampler.sample(cloud);
  return cloud;
}
}  // namespace

TEST(PrepareForSignature, StagesGiveWhatTheSameStepsGive)
{
  const auto mug = sampledMug();
  pcl_grasp::ViewPreprocessing steps;
  steps.voxel_leaf_m = 0.004f;
  steps.outlier_mean_k = 10;
  pcl_grasp::ViewPreprocessing stages;
  stages.stages = {pcl_grasp::makeVoxelGridStage<pcl::PointXYZ>({0.004f, 1}),
                   pcl_grasp::makeOutlierRemovalStage<pcl::PointXYZ>({10, 2.0})};
  stages.stages_source = "pipeline.yaml";
  const auto a = pcl_grasp::prepareForSignature(mug, steps);
  const auto b = pcl_grasp::prepareForSignature(mug, stages);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_LT(a.size(), mug.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_EQ(a[i].getVector3fMap(), b[i].getVector3fMap()) << i;
  EXPECT_EQ(stages.toString(), "filters=pipeline.yaml (voxel_grid, outlier_removal)");
}

TEST(PrepareForSignature, TheVoxelNeighbourStageRunsAsConfigured)
{
  const auto mug = sampledMug();
  const auto voxel = pcl_grasp::makeVoxelGridStage<pcl::PointXYZ>({0.003f, 1});
  const auto after = [&](unsigned int min_block_points) {
    pcl_grasp::ViewPreprocessing preprocessing;
    preprocessing.stages = {voxel, pcl_grasp::makeVoxelNeighbourOutlierRemovalStage<pcl::PointXYZ>(
                                       {0.003f, min_block_points})};
    return pcl_grasp::prepareForSignature(mug, preprocessing).size();
  };
  pcl_grasp::ViewPreprocessing voxel_only;
  voxel_only.stages = {voxel};
  const std::size_t voxelised = pcl_grasp::prepareForSignature(mug, voxel_only).size();
  // 1 keeps every point; 8 of 27 cells drops the sparse parts of a 4000-point sample.
  EXPECT_EQ(after(1), voxelised);
  EXPECT_LT(after(8), voxelised);
}

TEST(PrepareForSignature, StagesAndStepsTogetherAreAParameterError)
{
  pcl_grasp::ViewPreprocessing both;
  both.voxel_leaf_m = 0.003f;
  both.stages = {pcl_grasp::makeVoxelGridStage<pcl::PointXYZ>({0.003f, 1})};
  both.stages_source = "my.yaml";
  try {
    pcl_grasp::prepareForSignature(sampledMug(), both);
    ADD_FAILURE() << "no ParameterError";
  }
  catch (const pcl_grasp::ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("my.yaml"), std::string::npos) << e.what();
  }
}
