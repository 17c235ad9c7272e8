#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/filters/filter_stages.h>
#include <pcl_grasp/filters/voxel_neighbour_outlier_removal.h>
#include <pcl_grasp/filters/voxel_neighbour_outlier_removal_stage.h>

#include <pcl/filters/voxel_grid.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include "expect_error.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using pcl_grasp::VoxelNeighbourOutlierRemoval;
using Parameters = pcl_grasp::VoxelNeighbourOutlierRemovalParameters;

namespace
{
using pcl_grasp_test::expectParameterError;
const float kNaN = std::numeric_limits<float>::quiet_NaN();

Cloud::Ptr
cloudOf(const std::vector<pcl::PointXYZ>& points)
{
  auto cloud = std::make_shared<Cloud>();
  for (const auto& p : points)
    cloud->push_back(p);
  return cloud;
}

/** The kept indices, in order, as the filter's index output. */
pcl::Indices
keptIndices(const Cloud::ConstPtr& cloud, const Parameters& parameters,
            const pcl::IndicesPtr& selection = nullptr, bool negative = false)
{
  VoxelNeighbourOutlierRemoval<pcl::PointXYZ> filter;
  filter.setParameters(parameters);
  filter.setInputCloud(cloud);
  if (selection)
    filter.setIndices(selection);
  filter.setNegative(negative);
  pcl::Indices kept;
  filter.filter(kept);
  return kept;
}

/** The definition, pair by pair: a point is kept when at least min_block_points selected finite
 * points (itself included) lie in cells whose numbers differ from its own by at most 1 on every
 * axis. */
pcl::Indices
bruteForceKept(const Cloud& cloud, const pcl::Indices& selection, const Parameters& parameters,
               bool negative = false)
{
  const auto cell = [&](const pcl::PointXYZ& p, int axis) {
    return std::floor(static_cast<double>(p.data[axis]) / parameters.cell_size_m);
  };
  const auto finite = [](const pcl::PointXYZ& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
  };
  pcl::Indices kept;
  for (const auto i : selection) {
    if (!finite(cloud[i]))
      continue;
    unsigned int block_points = 0;
    for (const auto j : selection) {
      if (!finite(cloud[j]))
        continue;
      bool near = true;
      for (int axis = 0; axis < 3; ++axis)
        near = near && std::abs(cell(cloud[i], axis) - cell(cloud[j], axis)) <= 1.0;
      block_points += near ? 1 : 0;
    }
    if ((block_points >= parameters.min_block_points) != negative)
      kept.push_back(i);
  }
  return kept;
}

pcl::Indices
allIndices(const Cloud& cloud)
{
  pcl::Indices indices(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i)
    indices[i] = static_cast<pcl::index_t>(i);
  return indices;
}

/** Clusters of a few points per cell, a surface-like sheet, and uniform noise around them, with
 * points on cell boundaries (coordinates that are exact multiples of the cell). */
Cloud::Ptr
randomCloud(unsigned int seed, std::size_t n, float cell)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> box(-20.f * cell, 20.f * cell);
  std::normal_distribution<float> spread(0.f, 1.5f * cell);
  std::uniform_int_distribution<int> kind(0, 3), grid(-20, 20);
  auto cloud = std::make_shared<Cloud>();
  pcl::PointXYZ centre(box(rng), box(rng), box(rng));
  for (std::size_t i = 0; i < n; ++i) {
    switch (kind(rng)) {
    case 0:  // noise
      cloud->push_back(pcl::PointXYZ(box(rng), box(rng), box(rng)));
      break;
    case 1:  // a sheet z = 0.3 x
    {
      const float x = box(rng), y = box(rng);
      cloud->push_back(pcl::PointXYZ(x, y, 0.3f * x));
      break;
    }
    case 2:  // on cell boundaries
      cloud->push_back(pcl::PointXYZ(grid(rng) * cell, grid(rng) * cell, grid(rng) * cell));
      break;
    default:  // a blob
      if (i % 50 == 0)
        centre = pcl::PointXYZ(box(rng), box(rng), box(rng));
      cloud->push_back(pcl::PointXYZ(centre.x + spread(rng), centre.y + spread(rng),
                                     centre.z + spread(rng)));
    }
  }
  return cloud;
}

}  // namespace

TEST(VoxelNeighbourOutlierRemoval, KeepsAPlaneOfCellsAndDropsIsolatedPoints)
{
  // Unit cells: a 3 x 3 sheet of one point per cell, an isolated point and a pair of neighbours.
  std::vector<pcl::PointXYZ> points;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      points.emplace_back(0.5f + i, 0.5f + j, 0.5f);
  points.emplace_back(10.5f, 10.5f, 10.5f);
  points.emplace_back(20.5f, 20.5f, 20.5f);
  points.emplace_back(21.5f, 20.5f, 20.5f);
  // Corners of the sheet see 4 points (2 x 2), its edges 6, its centre 9.
  EXPECT_EQ(keptIndices(cloudOf(points), {1.f, 4}), (pcl::Indices{0, 1, 2, 3, 4, 5, 6, 7, 8}));
  EXPECT_EQ(keptIndices(cloudOf(points), {1.f, 5}), (pcl::Indices{1, 3, 4, 5, 7}));
  EXPECT_EQ(keptIndices(cloudOf(points), {1.f, 9}), (pcl::Indices{4}));
  EXPECT_EQ(keptIndices(cloudOf(points), {1.f, 2}),
            (pcl::Indices{0, 1, 2, 3, 4, 5, 6, 7, 8, 10, 11}));
  EXPECT_EQ(keptIndices(cloudOf(points), {1.f, 1}).size(), points.size());
}

TEST(VoxelNeighbourOutlierRemoval, BlocksAreCellsNotDistances)
{
  // Cells of 1: 0.9 and 1.1 are neighbours (cells 0 and 1), 0.1 and 2.9 (cells 0 and 2) are not
  // although 0.1 and 1.9 (cells 0 and 1) are; floor makes -0.1 cell -1, a neighbour of 0.9.
  const auto pair = [](float a, float b) {
    return keptIndices(cloudOf({{a, 0.f, 0.f}, {b, 0.f, 0.f}}), {1.f, 2}).size();
  };
  EXPECT_EQ(pair(0.9f, 1.1f), 2u);
  EXPECT_EQ(pair(0.1f, 1.9f), 2u);
  EXPECT_EQ(pair(0.1f, 2.9f), 0u);
  EXPECT_EQ(pair(-0.1f, 0.9f), 2u);
  EXPECT_EQ(pair(-1.1f, 0.9f), 0u);
  // Diagonal neighbours count too (27 cells, not 7).
  EXPECT_EQ(keptIndices(cloudOf({{0.5f, 0.5f, 0.5f}, {1.5f, 1.5f, 1.5f}}), {1.f, 2}).size(), 2u);
  // Several points in one cell all count.
  EXPECT_EQ(keptIndices(cloudOf({{0.1f, 0.1f, 0.1f}, {0.2f, 0.2f, 0.2f}, {0.3f, 0.3f, 0.3f}}),
                        {1.f, 3})
                .size(),
            3u);
}

TEST(VoxelNeighbourOutlierRemoval, MatchesBruteForceOnRandomClouds)
{
  for (unsigned int seed = 1; seed <= 6; ++seed)
    for (const float cell : {0.003f, 0.01f, 0.5f})
      for (const unsigned int min_points : {1u, 3u, 5u, 9u}) {
        const auto cloud = randomCloud(seed, 1500, cell);
        const Parameters parameters{cell, min_points};
        const auto expected = bruteForceKept(*cloud, allIndices(*cloud), parameters);
        EXPECT_EQ(keptIndices(cloud, parameters), expected)
            << "seed " << seed << " cell " << cell << " min " << min_points;
        // A filter that would keep everything or nothing checks little.
        if (min_points == 5u)
          EXPECT_TRUE(!expected.empty() && expected.size() < cloud->size());
      }
}

TEST(VoxelNeighbourOutlierRemoval, CountsAndKeepsOnlyTheSelectedPoints)
{
  const auto cloud = randomCloud(11, 2000, 0.01f);
  auto selection = std::make_shared<pcl::Indices>();
  for (std::size_t i = 0; i < cloud->size(); i += 3)
    selection->push_back(static_cast<pcl::index_t>(cloud->size() - 1 - i));  // descending order
  const Parameters parameters{0.01f, 4};
  const auto expected = bruteForceKept(*cloud, *selection, parameters);
  EXPECT_EQ(keptIndices(cloud, parameters, selection), expected);
  // Unselected points are not neighbours: the whole cloud keeps a different set.
  pcl::Indices from_all = bruteForceKept(*cloud, allIndices(*cloud), parameters);
  pcl::Indices selected_from_all;
  for (const auto i : *selection)
    if (std::find(from_all.begin(), from_all.end(), i) != from_all.end())
      selected_from_all.push_back(i);
  EXPECT_NE(selected_from_all, expected);
}

TEST(VoxelNeighbourOutlierRemoval, NegativeKeepsTheRemovedPointsAndRemovedIndicesAreTheRest)
{
  auto cloud = randomCloud(5, 1000, 0.01f);
  (*cloud)[3].x = kNaN;
  (*cloud)[400].z = std::numeric_limits<float>::infinity();
  auto selection = std::make_shared<pcl::Indices>();
  for (std::size_t i = 0; i < cloud->size(); i += 2)
    selection->push_back(static_cast<pcl::index_t>(i));
  selection->push_back(3);
  const Parameters parameters{0.01f, 5};

  for (const bool negative : {false, true}) {
    VoxelNeighbourOutlierRemoval<pcl::PointXYZ> filter(true);
    filter.setParameters(parameters);
    filter.setInputCloud(cloud);
    filter.setIndices(selection);
    filter.setNegative(negative);
    pcl::Indices kept;
    filter.filter(kept);
    EXPECT_EQ(kept, bruteForceKept(*cloud, *selection, parameters, negative)) << negative;

    // Removed: the rest of the selection, in selection order, non-finite points included.
    pcl::Indices rest;
    for (const auto i : *selection)
      if (std::find(kept.begin(), kept.end(), i) == kept.end())
        rest.push_back(i);
    EXPECT_EQ(*filter.getRemovedIndices(), rest) << negative;
    EXPECT_NE(std::find(rest.begin(), rest.end(), 3), rest.end()) << negative;
    EXPECT_NE(std::find(rest.begin(), rest.end(), 400), rest.end()) << negative;

    // The cloud output is the kept points.
    Cloud output;
    filter.filter(output);
    ASSERT_EQ(output.size(), kept.size());
    for (std::size_t k = 0; k < kept.size(); ++k)
      EXPECT_EQ(output[k].getVector3fMap(), (*cloud)[kept[k]].getVector3fMap());
    EXPECT_TRUE(output.is_dense);
  }
}

TEST(VoxelNeighbourOutlierRemoval, NonFinitePointsAreNeitherKeptNorCounted)
{
  // Three points in one cell need min 3; with one of them NaN the other two fall short.
  const auto cloud =
      cloudOf({{0.1f, 0.1f, 0.1f}, {0.2f, 0.2f, 0.2f}, {kNaN, 0.3f, 0.3f}, {0.4f, 0.4f, 0.4f}});
  EXPECT_EQ(keptIndices(cloud, {1.f, 3}), (pcl::Indices{0, 1, 3}));
  (*cloud)[3].y = -std::numeric_limits<float>::infinity();
  EXPECT_TRUE(keptIndices(cloud, {1.f, 3}).empty());
  EXPECT_EQ(keptIndices(cloud, {1.f, 2}), (pcl::Indices{0, 1}));
  // Negative: the finite points that fail, never the non-finite ones.
  EXPECT_EQ(keptIndices(cloud, {1.f, 3}, nullptr, true), (pcl::Indices{0, 1}));
  // Only non-finite points: nothing, and no error.
  EXPECT_TRUE(keptIndices(cloudOf({{kNaN, kNaN, kNaN}}), {1.f, 1}).empty());
}

TEST(VoxelNeighbourOutlierRemoval, KeepOrganizedWritesNaNOverRemovedPoints)
{
  // A 4 x 3 organised image: a 3 x 3 patch of neighbours and a column of far points.
  auto cloud = std::make_shared<Cloud>(4, 3);
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 4; ++col)
      cloud->at(col, row) = col < 3 ? pcl::PointXYZ(0.5f + col, 0.5f + row, 0.5f)
                                    : pcl::PointXYZ(10.f * (row + 2), 0.f, 0.f);
  cloud->at(1, 1).x = kNaN;
  cloud->is_dense = false;

  VoxelNeighbourOutlierRemoval<pcl::PointXYZ> filter(true);
  filter.setParameters({1.f, 4});
  filter.setInputCloud(cloud);
  filter.setKeepOrganized(true);
  Cloud output;
  filter.filter(output);
  ASSERT_EQ(output.width, 4u);
  ASSERT_EQ(output.height, 3u);
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 4; ++col) {
      // The patch's corners see 3 points now that its centre is NaN; its edges see 5.
      const bool edge = col < 3 && (row == 1) != (col == 1);
      if (edge)
        EXPECT_EQ(output.at(col, row).getVector3fMap(), cloud->at(col, row).getVector3fMap());
      else
        EXPECT_TRUE(std::isnan(output.at(col, row).x)) << col << "," << row;
    }
  EXPECT_FALSE(output.is_dense);

  // Without keep_organized: the kept points, unorganised.
  filter.setKeepOrganized(false);
  filter.filter(output);
  EXPECT_EQ(output.height, 1u);
  EXPECT_EQ(output.size(), 4u);
}

TEST(VoxelNeighbourOutlierRemoval, KeepsColourOfPointXYZRGB)
{
  pcl::PointCloud<pcl::PointXYZRGB>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZRGB>);
  for (int i = 0; i < 4; ++i) {
    pcl::PointXYZRGB p(static_cast<std::uint8_t>(10 * i), 20, 30);
    p.x = 0.5f + (i % 2);
    p.y = 0.5f + (i / 2);
    p.z = i == 3 ? 9.f : 0.f;
    cloud->push_back(p);
  }
  VoxelNeighbourOutlierRemoval<pcl::PointXYZRGB> filter;
  filter.setParameters({1.f, 3});
  filter.setInputCloud(cloud);
  pcl::PointCloud<pcl::PointXYZRGB> output;
  filter.filter(output);
  ASSERT_EQ(output.size(), 3u);
  EXPECT_EQ(output[2].r, 20);
  EXPECT_EQ(output[2].b, 30);
}

TEST(VoxelNeighbourOutlierRemoval, BadParametersNameTheParameter)
{
  VoxelNeighbourOutlierRemoval<pcl::PointXYZ> filter;
  for (const float cell : {0.f, -0.003f, kNaN, std::numeric_limits<float>::infinity()})
    expectParameterError([&] { filter.setParameters({cell, 5}); },
                         {"VoxelNeighbourOutlierRemoval", "cell_size_m"});
  expectParameterError([&] { filter.setParameters({0.003f, 0}); }, {"min_block_points"});
  // A failed setParameters leaves the previous ones.
  EXPECT_EQ(filter.getParameters().cell_size_m, Parameters{}.cell_size_m);
}

TEST(VoxelNeighbourOutlierRemoval, TooManyCellsForTheExtentIsAParameterError)
{
  // 2^21 - 3 cells fit along an axis; 10 km at 3 mm does not.
  VoxelNeighbourOutlierRemoval<pcl::PointXYZ> filter;
  filter.setParameters({0.003f, 1});
  filter.setInputCloud(cloudOf({{0.f, 0.f, 0.f}, {0.f, 10000.f, 0.f}}));
  pcl::Indices kept;
  expectParameterError([&] { filter.filter(kept); }, {"cell_size_m", "along y"});
  filter.setInputCloud(cloudOf({{0.f, 0.f, 0.f}, {0.f, 6000.f, 0.f}}));
  filter.filter(kept);
  EXPECT_EQ(kept.size(), 2u);
  // Far from the origin is fine: cells are numbered from the selection's lowest.
  filter.setInputCloud(cloudOf({{5000.f, 0.f, 0.f}, {5000.001f, 0.f, 0.f}}));
  filter.setParameters({0.003f, 2});
  filter.filter(kept);
  EXPECT_EQ(kept.size(), 2u);
}

TEST(VoxelNeighbourOutlierRemovalStage, ErrorsNameTheStage)
{
  expectParameterError(
      [] { pcl_grasp::makeVoxelNeighbourOutlierRemovalStage<pcl::PointXYZ>({0.f, 5}, "outliers"); },
      {"outliers", "cell_size_m"});
  auto stage = pcl_grasp::makeVoxelNeighbourOutlierRemovalStage<pcl::PointXYZ>({0.003f, 5});
  EXPECT_EQ(stage->name(), "voxel_neighbour_outlier_removal");
  Cloud output;
  try {
    stage->apply(cloudOf({{0.f, 0.f, 0.f}, {kNaN, 0.f, 0.f}, {0.001f, 0.f, 0.f}}), output);
    ADD_FAILURE() << "no InputError";
  }
  catch (const pcl_grasp::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("voxel_neighbour_outlier_removal: needs at least "
                                         "min_block_points = 5 points with finite coordinates, "
                                         "got 2"),
              std::string::npos)
        << e.what();
  }
  expectParameterError(
      [&] { stage->apply(cloudOf({{0.f, 0.f, 0.f}, {1e5f, 0.f, 0.f}, {0.f, 1.f, 0.f}, {0.f, 2.f, 0.f}, {0.f, 3.f, 0.f}}), output); },
      {"voxel_neighbour_outlier_removal: VoxelNeighbourOutlierRemoval: cell_size_m"});
  // No finite points: an empty output, as every stage gives.
  stage->apply(cloudOf({{kNaN, kNaN, kNaN}}), output);
  EXPECT_TRUE(output.empty());
  EXPECT_THROW(stage->apply(nullptr, output), pcl_grasp::InputError);
}

TEST(VoxelNeighbourOutlierRemovalStage, DropsNonFinitePointsOfACloudThatClaimsToBeDense)
{
  auto cloud = randomCloud(3, 800, 0.01f);
  (*cloud)[10].x = kNaN;
  cloud->is_dense = true;
  auto stage = pcl_grasp::makeVoxelNeighbourOutlierRemovalStage<pcl::PointXYZ>({0.01f, 4});
  Cloud output;
  stage->apply(cloud, output);
  const auto expected = bruteForceKept(*cloud, allIndices(*cloud), {0.01f, 4});
  ASSERT_EQ(output.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k)
    EXPECT_EQ(output[k].getVector3fMap(), (*cloud)[expected[k]].getVector3fMap());
  EXPECT_TRUE(output.is_dense);
}

TEST(VoxelNeighbourOutlierRemovalStage, AfterTheVoxelGridKeepsAThinTubeAndDropsAStreak)
{
  // A 5 mm tube (a mug handle's) 6 cm long, densely sampled, and a flying pixels' streak: points
  // every 2 mm along a line of sight, as a depth edge leaves between an object and the table.
  auto cloud = std::make_shared<Cloud>();
  for (int i = 0; i < 600; ++i)
    for (int k = 0; k < 24; ++k) {
      const float angle = static_cast<float>(2.0 * M_PI * k / 24);
      cloud->push_back(
          pcl::PointXYZ(0.0001f * i, 0.0025f * std::cos(angle), 0.0025f * std::sin(angle)));
    }
  const std::size_t tube_points = cloud->size();
  for (int i = 0; i < 20; ++i)
    cloud->push_back(pcl::PointXYZ(0.03f, 0.03f + 0.0014f * i, 0.03f + 0.0014f * i));

  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setLeafSize(0.003f, 0.003f, 0.003f);
  grid.setInputCloud(cloud);
  auto voxelised = std::make_shared<Cloud>();
  grid.filter(*voxelised);

  auto stage = pcl_grasp::makeVoxelNeighbourOutlierRemovalStage<pcl::PointXYZ>({});
  Cloud output;
  stage->apply(voxelised, output);
  std::size_t tube_in = 0, tube_out = 0, streak_out = 0;
  for (const auto& p : *voxelised)
    tube_in += p.x <= 0.0601f && std::abs(p.y) < 0.004f ? 1 : 0;
  for (const auto& p : output) {
    const bool tube = p.x <= 0.0601f && std::abs(p.y) < 0.004f;
    tube_out += tube ? 1 : 0;
    streak_out += tube ? 0 : 1;
  }
  ASSERT_GT(tube_points, 0u);
  EXPECT_GT(tube_in, 40u);
  EXPECT_EQ(tube_out, tube_in);
  EXPECT_EQ(streak_out, 0u);
}
