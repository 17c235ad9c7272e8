#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/filters/filter_stages.h>

#include <pcl/common/io.h>
#include <pcl/common/transforms.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/filters/passthrough.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include "expect_error.h"

#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

namespace
{
using pcl_grasp_test::expectParameterError;
/** n x n x n points at (offset + i * spacing, ...), i = 0..n-1. */
Cloud::Ptr
makeGrid(int n, float spacing, float offset)
{
  auto cloud = std::make_shared<Cloud>();
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        cloud->push_back(pcl::PointXYZ(offset + i * spacing, offset + j * spacing, offset + k * spacing));
  return cloud;
}

bool
allFinite(const Cloud& cloud)
{
  for (const auto& p : cloud)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      return false;
  return true;
}

}  // namespace

TEST(VoxelGridStage, GridOfOneMillimetreWithTwoMillimetreLeavesGives125Centroids)
{
  // Points at 0.5, 1.5, ..., 9.5 mm sit a quarter leaf from every voxel boundary (multiples of 2 mm),
  // so float rounding cannot move one across: 5 voxels per axis of 8 points each.
  const Cloud::Ptr grid = makeGrid(10, 0.001f, 0.0005f);
  const auto stage = pcl_grasp::makeVoxelGridStage<pcl::PointXYZ>({0.002f, 1});
  Cloud output;
  stage->apply(grid, output);
  ASSERT_EQ(output.size(), 125u);
  bool seen[5][5][5] = {};
  for (const auto& p : output) {
    int voxel[3];
    for (int axis = 0; axis < 3; ++axis) {
      const float mm = p.getVector3fMap()[axis] * 1000.f;
      voxel[axis] = static_cast<int>(std::lround((mm - 1.f) / 2.f));
      ASSERT_NEAR(mm, 2.f * voxel[axis] + 1.f, 1e-3f);  // centroid of 0.5 + 2j and 1.5 + 2j mm
      ASSERT_GE(voxel[axis], 0);
      ASSERT_LT(voxel[axis], 5);
    }
    EXPECT_FALSE(seen[voxel[0]][voxel[1]][voxel[2]]);
    seen[voxel[0]][voxel[1]][voxel[2]] = true;
  }
  EXPECT_EQ(stage->name(), "voxel_grid");
  EXPECT_TRUE(stage->transform().matrix().isIdentity());
}

TEST(VoxelGridStage, IsPclsVoxelGridOfAllFieldsBitForBit)
{
  // Random points, many voxels with several: the stage's PointXYZ centroids (of the coordinates
  // alone) and its PointXYZRGB ones (of every field) are those of pcl::VoxelGrid as a PCL user
  // sets it up, value for value and in the same order.
  std::mt19937 engine(17);
  std::uniform_real_distribution<float> coordinate(-0.02f, 0.03f);
  std::uniform_int_distribution<int> channel(0, 255);
  pcl::PointCloud<pcl::PointXYZRGB>::Ptr coloured(new pcl::PointCloud<pcl::PointXYZRGB>);
  for (int i = 0; i < 5000; ++i) {
    pcl::PointXYZRGB p(static_cast<std::uint8_t>(channel(engine)),
                       static_cast<std::uint8_t>(channel(engine)),
                       static_cast<std::uint8_t>(channel(engine)));
    p.x = coordinate(engine);
    p.y = coordinate(engine);
    p.z = 0.3f * coordinate(engine);
    coloured->push_back(p);
  }
  auto plain = std::make_shared<Cloud>();
  pcl::copyPointCloud(*coloured, *plain);

  const auto expectSame = [](const auto& stage_output, const auto& pcl_output) {
    ASSERT_EQ(stage_output.size(), pcl_output.size());
    for (std::size_t i = 0; i < stage_output.size(); ++i) {
      ASSERT_EQ(stage_output[i].x, pcl_output[i].x) << i;
      ASSERT_EQ(stage_output[i].y, pcl_output[i].y) << i;
      ASSERT_EQ(stage_output[i].z, pcl_output[i].z) << i;
    }
  };
  Cloud stage_plain, pcl_plain;
  pcl_grasp::makeVoxelGridStage<pcl::PointXYZ>({0.004f, 1})->apply(plain, stage_plain);
  pcl::VoxelGrid<pcl::PointXYZ> voxel_grid;
  voxel_grid.setLeafSize(0.004f, 0.004f, 0.004f);
  voxel_grid.setInputCloud(plain);
  voxel_grid.filter(pcl_plain);
  ASSERT_LT(pcl_plain.size(), 1000u);  // voxels of several points each
  expectSame(stage_plain, pcl_plain);

  pcl::PointCloud<pcl::PointXYZRGB> stage_coloured, pcl_coloured;
  pcl_grasp::makeVoxelGridStage<pcl::PointXYZRGB>({0.004f, 1})->apply(coloured, stage_coloured);
  pcl::VoxelGrid<pcl::PointXYZRGB> coloured_grid;
  coloured_grid.setLeafSize(0.004f, 0.004f, 0.004f);
  coloured_grid.setInputCloud(coloured);
  coloured_grid.filter(pcl_coloured);
  expectSame(stage_coloured, pcl_coloured);
  for (std::size_t i = 0; i < stage_coloured.size(); ++i)
    ASSERT_EQ(stage_coloured[i].rgba, pcl_coloured[i].rgba) << "colours are averaged too";
}

TEST(VoxelGridStage, MinPointsPerVoxelDropsSparseVoxels)
{
  Cloud::Ptr grid = makeGrid(10, 0.001f, 0.0005f);
  grid->push_back(pcl::PointXYZ(0.0305f, 0.0305f, 0.0305f));  // alone in its voxel
  const auto stage = pcl_grasp::makeVoxelGridStage<pcl::PointXYZ>({0.002f, 8});
  Cloud output;
  stage->apply(grid, output);
  EXPECT_EQ(output.size(), 125u);
}

TEST(VoxelGridStage, WorksInPlace)
{
  Cloud::Ptr grid = makeGrid(10, 0.001f, 0.0005f);
  pcl_grasp::makeVoxelGridStage<pcl::PointXYZ>({0.002f, 1})->apply(grid, *grid);
  EXPECT_EQ(grid->size(), 125u);
}

TEST(VoxelGridStage, LeafTooSmallForTheExtentIsAParameterError)
{
  // PCL itself would warn and return the input unfiltered.
  auto wide = std::make_shared<Cloud>();
  wide->push_back(pcl::PointXYZ(0.f, 0.f, 0.f));
  wide->push_back(pcl::PointXYZ(100.f, 100.f, 100.f));
  const auto stage = pcl_grasp::makeVoxelGridStage<pcl::PointXYZ>({0.001f, 1}, "downsample");
  Cloud output;
  expectParameterError([&] { stage->apply(wide, output); }, {"downsample", "leaf_size_m"});

  // Narrow, but so far from the origin that the voxel numbers overflow an int.
  auto far = std::make_shared<Cloud>();
  far->push_back(pcl::PointXYZ(1e7f, 0.f, 0.f));
  far->push_back(pcl::PointXYZ(1e7f, 0.001f, 0.f));
  expectParameterError([&] { stage->apply(far, output); }, {"downsample", "leaf_size_m"});
}

TEST(VoxelGridStage, BadParametersAreParameterErrorsNamingTheParameter)
{
  for (const float leaf : {0.f, -0.001f, NAN, INFINITY})
    expectParameterError([&] { pcl_grasp::makeVoxelGridStage<pcl::PointXYZ>({leaf, 1}); },
                         {"voxel_grid", "leaf_size_m"});
  expectParameterError([] { pcl_grasp::makeVoxelGridStage<pcl::PointXYZ>({0.003f, 0}); },
                       {"voxel_grid", "min_points_per_voxel"});
}

TEST(CropBoxStage, KeepsExactlyThePointsInsideTheBox)
{
  const Cloud::Ptr grid = makeGrid(10, 0.01f, 0.005f);
  pcl_grasp::CropBoxParameters parameters;
  parameters.min_m = Eigen::Vector3f(0.02f, -1.f, 0.03f);
  parameters.max_m = Eigen::Vector3f(0.06f, 0.041f, 0.071f);
  auto inside = [&](const pcl::PointXYZ& p) {
    return (p.getVector3fMap().array() >= parameters.min_m.array()).all() &&
           (p.getVector3fMap().array() <= parameters.max_m.array()).all();
  };
  std::size_t expected = 0;
  for (const auto& p : *grid)
    expected += inside(p) ? 1 : 0;
  ASSERT_EQ(expected, 4u * 4u * 4u);  // x: 25..55 mm, y: 5..35 mm, z: 35..65 mm

  Cloud output;
  pcl_grasp::makeCropBoxStage<pcl::PointXYZ>(parameters)->apply(grid, output);
  ASSERT_EQ(output.size(), expected);
  for (const auto& p : output)
    EXPECT_TRUE(inside(p));

  parameters.negative = true;
  pcl_grasp::makeCropBoxStage<pcl::PointXYZ>(parameters)->apply(grid, output);
  ASSERT_EQ(output.size(), grid->size() - expected);
  for (const auto& p : output)
    EXPECT_FALSE(inside(p));
}

TEST(CropBoxStage, InfiniteBoundsLeaveASideOpen)
{
  const Cloud::Ptr grid = makeGrid(10, 0.01f, 0.005f);
  pcl_grasp::CropBoxParameters parameters;
  parameters.min_m = Eigen::Vector3f::Constant(-INFINITY);
  parameters.max_m = Eigen::Vector3f(INFINITY, INFINITY, 0.05f);
  Cloud output;
  pcl_grasp::makeCropBoxStage<pcl::PointXYZ>(parameters)->apply(grid, output);
  EXPECT_EQ(output.size(), 500u);
}

TEST(CropBoxStage, BadParametersAreParameterErrorsNamingTheParameter)
{
  pcl_grasp::CropBoxParameters reversed;
  reversed.min_m = Eigen::Vector3f(0.f, 1.f, 0.f);
  reversed.max_m = Eigen::Vector3f(1.f, 0.5f, 1.f);
  expectParameterError([&] { pcl_grasp::makeCropBoxStage<pcl::PointXYZ>(reversed, "table_crop"); },
                       {"table_crop", "min_m.y", "max_m.y"});
  pcl_grasp::CropBoxParameters not_a_number;
  not_a_number.max_m.z() = NAN;
  expectParameterError([&] { pcl_grasp::makeCropBoxStage<pcl::PointXYZ>(not_a_number); },
                       {"crop_box", "max_m.z"});
}

TEST(OutlierRemovalStage, RemovesTheOneFarOutlierAndNothingElse)
{
  Cloud::Ptr cloud = makeGrid(10, 0.01f, 0.f);
  cloud->push_back(pcl::PointXYZ(1.f, 1.f, 1.f));
  Cloud output;
  pcl_grasp::makeOutlierRemovalStage<pcl::PointXYZ>({})->apply(cloud, output);
  ASSERT_EQ(output.size(), 1000u);
  for (const auto& p : output)
    EXPECT_LT(p.x, 0.5f);
}

TEST(OutlierRemovalStage, NonFinitePointsAreDroppedEvenIfTheCloudClaimsToBeDense)
{
  // PCL's StatisticalOutlierRemoval alone keeps NaN points (their score is 0).
  for (const bool is_dense : {false, true}) {
    Cloud::Ptr cloud = makeGrid(10, 0.01f, 0.f);
    cloud->push_back(pcl::PointXYZ(1.f, 1.f, 1.f));
    cloud->push_back(pcl::PointXYZ(NAN, NAN, NAN));
    cloud->push_back(pcl::PointXYZ(0.f, INFINITY, 0.f));
    cloud->is_dense = is_dense;
    Cloud output;
    pcl_grasp::makeOutlierRemovalStage<pcl::PointXYZ>({})->apply(cloud, output);
    EXPECT_EQ(output.size(), 1000u) << "is_dense " << is_dense;
    EXPECT_TRUE(allFinite(output)) << "is_dense " << is_dense;
    EXPECT_TRUE(output.is_dense) << "is_dense " << is_dense;
  }
}

TEST(OutlierRemovalStage, OrganisedInputIsSearchedWithAKdTree)
{
  // Not a camera image, so PCL's organised-neighbour search would find wrong neighbours.
  Cloud::Ptr cloud = makeGrid(10, 0.01f, 0.f);
  (*cloud)[555] = pcl::PointXYZ(1.f, 1.f, 1.f);
  cloud->width = 100;
  cloud->height = 10;
  Cloud output;
  pcl_grasp::makeOutlierRemovalStage<pcl::PointXYZ>({})->apply(cloud, output);
  ASSERT_EQ(output.size(), 999u);
  for (const auto& p : output)
    EXPECT_LT(p.x, 0.5f);
}

TEST(OutlierRemovalStage, NoMoreFinitePointsThanMeanKIsAnInputError)
{
  Cloud::Ptr cloud = makeGrid(2, 0.01f, 0.f);  // 8 points
  Cloud output;
  try {
    pcl_grasp::makeOutlierRemovalStage<pcl::PointXYZ>({8, 1.0})->apply(cloud, output);
    ADD_FAILURE() << "8 points accepted with mean_k = 8";
  }
  catch (const pcl_grasp::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("outlier_removal"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("mean_k"), std::string::npos) << e.what();
  }
  // Of 8 scores none can exceed the mean by more than 7 / sqrt(8) = 2.47 sample stddevs.
  pcl_grasp::makeOutlierRemovalStage<pcl::PointXYZ>({7, 2.5})->apply(cloud, output);
  EXPECT_EQ(output.size(), 8u);
}

TEST(OutlierRemovalStage, BadParametersAreParameterErrorsNamingTheParameter)
{
  expectParameterError([] { pcl_grasp::makeOutlierRemovalStage<pcl::PointXYZ>({0, 2.0}); },
                       {"outlier_removal", "mean_k"});
  for (const double multiplier : {-1.0, static_cast<double>(NAN), static_cast<double>(INFINITY)})
    expectParameterError(
        [&] { pcl_grasp::makeOutlierRemovalStage<pcl::PointXYZ>({20, multiplier}, "sor"); },
        {"sor", "stddev_multiplier"});
}

TEST(PclFilterStage, EmptyInputGivesEmptyOutputAndMissingInputIsAnInputError)
{
  const auto stage = pcl_grasp::makeVoxelGridStage<pcl::PointXYZ>({});
  Cloud output = *makeGrid(2, 1.f, 0.f);
  stage->apply(std::make_shared<Cloud>(), output);
  EXPECT_TRUE(output.empty());

  auto only_nan = std::make_shared<Cloud>();
  only_nan->push_back(pcl::PointXYZ(NAN, 0.f, 0.f));
  only_nan->is_dense = false;
  stage->apply(only_nan, output);
  EXPECT_TRUE(output.empty());

  try {
    stage->apply(Cloud::ConstPtr(), output);
    ADD_FAILURE() << "null input accepted";
  }
  catch (const pcl_grasp::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("voxel_grid"), std::string::npos) << e.what();
  }
}

TEST(PclFilterStage, WrapsAnyPclFilter)
{
  auto pass = std::make_shared<pcl::PassThrough<pcl::PointXYZ>>();
  pass->setFilterFieldName("z");
  pass->setFilterLimits(0.f, 0.04f);
  pcl_grasp::PclFilterStage<pcl::PointXYZ> stage("z_pass", pass);
  Cloud output;
  stage.apply(makeGrid(10, 0.01f, 0.005f), output);
  EXPECT_EQ(output.size(), 400u);
  EXPECT_EQ(stage.name(), "z_pass");
  EXPECT_THROW(pcl_grasp::PclFilterStage<pcl::PointXYZ>("none", nullptr), pcl_grasp::ParameterError);
}

TEST(AlignmentStages, TransformIsTheAlignmentsTransform)
{
  const Cloud::Ptr grid = makeGrid(4, 0.01f, 0.f);
  auto box = std::make_shared<Cloud>();
  for (const auto& p : *grid)
    box->push_back(pcl::PointXYZ(3.f * p.x, 2.f * p.y, p.z));
  const Eigen::Affine3f pose = Eigen::Translation3f(0.2f, 0.3f, -0.1f) *
                               Eigen::AngleAxisf(0.7f, Eigen::Vector3f(1.f, 2.f, 3.f).normalized());
  auto input = std::make_shared<Cloud>();
  pcl::transformPointCloud(*box, *input, pose);

  const pcl_grasp::UprightAlignmentParameters parameters{pose.linear() * Eigen::Vector3f::UnitZ(),
                                                         true};
  const auto upright = pcl_grasp::makeUprightAlignmentStage<pcl::PointXYZ>(parameters);
  Cloud from_stage;
  upright->apply(input, from_stage);
  pcl_grasp::UprightAlignment<pcl::PointXYZ> alignment;
  alignment.setParameters(parameters);
  alignment.setInputCloud(input);
  Cloud direct;
  alignment.filter(direct);
  ASSERT_EQ(from_stage.size(), direct.size());
  for (std::size_t i = 0; i < direct.size(); ++i)
    ASSERT_EQ(from_stage[i].getVector3fMap(), direct[i].getVector3fMap());
  EXPECT_TRUE(upright->transform().isApprox(alignment.getTransform()));
  EXPECT_FALSE(upright->transform().matrix().isIdentity(1e-3f));
  EXPECT_EQ(upright->name(), "upright_alignment");

  const auto principal = pcl_grasp::makePrincipalAxesAlignmentStage<pcl::PointXYZ>();
  Cloud aligned;
  principal->apply(input, aligned);
  for (std::size_t i = 0; i < aligned.size(); ++i)
    ASSERT_LT((principal->transform() * (*input)[i].getVector3fMap() - aligned[i].getVector3fMap())
                  .norm(),
              1e-6f);
  EXPECT_EQ(principal->name(), "principal_axes_alignment");
}

TEST(AlignmentStages, ErrorsNameTheStage)
{
  expectParameterError(
      [] { pcl_grasp::makeUprightAlignmentStage<pcl::PointXYZ>({Eigen::Vector3f::Zero()}, "stand"); },
      {"stand", "up"});
  auto two = std::make_shared<Cloud>();
  two->push_back(pcl::PointXYZ(0.f, 0.f, 0.f));
  two->push_back(pcl::PointXYZ(1.f, 0.f, 0.f));
  Cloud output;
  try {
    pcl_grasp::makePrincipalAxesAlignmentStage<pcl::PointXYZ>("pca")->apply(two, output);
    ADD_FAILURE() << "two points accepted";
  }
  catch (const pcl_grasp::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("pca: ", 0), 0u) << e.what();
  }
}
