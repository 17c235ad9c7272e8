#include <pcl_grasp/classifiers/cross_validation.h>
#include <pcl_grasp/classifiers/feature_table.h>
#include <pcl_grasp/classifiers/svm_parameters.h>
#include <pcl_grasp/core/errors.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <random>
#include <string>
#include <utility>
#include <vector>

using pcl_grasp::EvaluationResult;
using pcl_grasp::FeatureTable;
using pcl_grasp::ParameterGrid;
using pcl_grasp::SvmParameters;

namespace
{
const std::vector<std::string> kClasses = {"bottle", "plate", "mug"};

/** [mean z, 1 if more than 10 points else 0]. */
class MeanZEstimator : public pcl_grasp::SignatureEstimator
{
public:
  std::string
  name() const override
  {
    return "mean_z";
  }
  std::vector<std::string>
  entryNames() const override
  {
    return {"mean_z", "many_points"};
  }
  std::string
  configuration() const override
  {
    return "mean_z";
  }
  std::vector<float>
  compute(const Cloud& cloud) override
  {
    double sum = 0.0;
    for (const auto& p : cloud.points)
      sum += p.z;
    return {static_cast<float>(sum / static_cast<double>(cloud.size())),
            cloud.size() > 10 ? 1.f : 0.f};
  }
};

/** MeanZEstimator that rejects clouds of exactly reject_size points (InputError). */
class RejectingEstimator : public MeanZEstimator
{
public:
  explicit RejectingEstimator(std::size_t reject_size) : reject_size_(reject_size) {}
  std::vector<float>
  compute(const Cloud& cloud) override
  {
    if (cloud.size() == reject_size_)
      throw pcl_grasp::InputError("too few points");
    return MeanZEstimator::compute(cloud);
  }

private:
  std::size_t reject_size_;
};

/** A 3 x 3 x layers grid of points, spacing 0.01 m horizontally, z from z0 by 0.01 m. */
pcl::PointCloud<pcl::PointXYZ>
gridCloud(int layers, float z0)
{
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (int k = 0; k < layers; ++k)
    for (int i = -1; i <= 1; ++i)
      for (int j = -1; j <= 1; ++j)
        cloud.push_back(pcl::PointXYZ(0.01f * i + 0.2f, 0.015f * j, z0 + 0.01f * k));
  return cloud;
}

/** views_per_object rows per object; objects_per_class objects of each class, interleaved
 * (object i has class i % classes). Class c's rows sit around 1 + separation * e_c. */
FeatureTable
blobTable(std::size_t objects_per_class, std::size_t views_per_object, float separation,
          float sigma, unsigned seed, std::size_t dimensions = 3,
          const std::vector<std::string>& classes = kClasses)
{
  std::mt19937 engine(seed);
  std::normal_distribution<float> noise(0.f, sigma);
  FeatureTable table;
  for (std::size_t d = 0; d < dimensions; ++d)
    table.entry_names.push_back("f" + std::to_string(d));
  const std::size_t objects = objects_per_class * classes.size();
  for (std::size_t i = 0; i < objects; ++i)
    for (std::size_t v = 0; v < views_per_object; ++v) {
      std::vector<float> row(dimensions, 1.f);
      row[i % classes.size()] += separation;
      for (auto& value : row)
        value += noise(engine);
      table.rows.push_back(row);
      table.object.push_back(i);
      table.labels.push_back(classes[i % classes.size()]);
    }
  return table;
}

std::vector<std::size_t>
range(std::size_t begin, std::size_t end)
{
  std::vector<std::size_t> indices;
  for (std::size_t i = begin; i < end; ++i)
    indices.push_back(i);
  return indices;
}

SvmParameters
linear(double C = 1.0)
{
  SvmParameters p;
  p.kernel = SvmParameters::Kernel::linear;
  p.C = C;
  return p;
}

void
expectPerfect(const EvaluationResult& result)
{
  EXPECT_EQ(result.accuracy, 1.0);
  EXPECT_EQ(result.object_accuracy, 1.0);
  ASSERT_EQ(result.per_class.size(), kClasses.size());
  for (std::size_t c = 0; c < kClasses.size(); ++c) {
    EXPECT_EQ(result.per_class[c].train_error, 0.0) << kClasses[c];
    EXPECT_EQ(result.per_class[c].test_error, 0.0) << kClasses[c];
    EXPECT_EQ(result.per_class[c].precision, 1.0) << kClasses[c];
    EXPECT_EQ(result.per_class[c].recall, 1.0) << kClasses[c];
    EXPECT_EQ(result.per_class[c].f1, 1.0) << kClasses[c];
  }
}

}  // namespace

TEST(FeatureTable, SubsetKeepsTableOrderAndIgnoresDuplicates)
{
  FeatureTable table;
  table.entry_names = {"a"};
  for (std::size_t i = 0; i < 6; ++i) {
    table.rows.push_back({static_cast<float>(i)});
    table.object.push_back(i % 3);
    table.labels.push_back("l" + std::to_string(i % 3));
  }
  const FeatureTable s = table.subset({2, 0, 2});
  EXPECT_EQ(s.entry_names, table.entry_names);
  const std::vector<std::vector<float>> rows = {{0.f}, {2.f}, {3.f}, {5.f}};
  const std::vector<std::size_t> objects = {0, 2, 0, 2};
  const std::vector<std::string> labels = {"l0", "l2", "l0", "l2"};
  EXPECT_EQ(s.rows, rows);
  EXPECT_EQ(s.object, objects);
  EXPECT_EQ(s.labels, labels);
  EXPECT_TRUE(table.subset({7}).rows.empty());
}

TEST(FeatureTable, AppendAddsRowsFailuresAndTime)
{
  FeatureTable a, b;
  a.entry_names = b.entry_names = {"x", "y"};
  a.rows = {{1.f, 2.f}};
  a.object = {0};
  a.labels = {"mug"};
  a.compute_microseconds = 3.0;
  b.rows = {{3.f, 4.f}, {5.f, 6.f}};
  b.object = {1, 2};
  b.labels = {"plate", "bottle"};
  b.failures = {"b view 0: bad"};
  b.compute_microseconds = 4.5;
  a.append(b);
  ASSERT_EQ(a.rows.size(), 3u);
  EXPECT_EQ(a.rows[2], (std::vector<float>{5.f, 6.f}));
  EXPECT_EQ(a.object, (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(a.labels, (std::vector<std::string>{"mug", "plate", "bottle"}));
  EXPECT_EQ(a.failures, b.failures);
  EXPECT_DOUBLE_EQ(a.compute_microseconds, 7.5);
}

TEST(FeatureTable, AppendToAnEmptyTableTakesTheEntryNames)
{
  FeatureTable empty, b;
  b.entry_names = {"x"};
  b.rows = {{1.f}};
  b.object = {0};
  b.labels = {"mug"};
  empty.append(b);
  EXPECT_EQ(empty.entry_names, b.entry_names);
  EXPECT_EQ(empty.rows.size(), 1u);
}

TEST(FeatureTable, AppendWithOtherEntryNamesIsAnInputError)
{
  FeatureTable a, b;
  a.entry_names = {"x"};
  a.rows = {{1.f}};
  a.object = {0};
  a.labels = {"mug"};
  b.entry_names = {"y"};
  b.rows = {{2.f}};
  b.object = {1};
  b.labels = {"mug"};
  EXPECT_THROW(a.append(b), pcl_grasp::InputError);
  EXPECT_EQ(a.rows.size(), 1u);
}

TEST(ComputeFeatureTable, OneRowPerViewOnTheAlignedCloud)
{
  // Object 0: two views; object 1: one view. Alignment puts the base on z = 0, so a grid of
  // layers at z0, z0 + 0.01, ... has mean z 0.005 * (layers - 1) whatever z0.
  const pcl_grasp::ObjectViews views = {{gridCloud(3, 1.0f), gridCloud(2, 0.5f)},
                                        {gridCloud(1, -2.0f)}};
  MeanZEstimator signature;
  const FeatureTable table =
      pcl_grasp::computeFeatureTable(views, {"mug", "plate"}, {"a.ply", "b.ply"}, signature);
  EXPECT_EQ(table.entry_names, signature.entryNames());
  ASSERT_EQ(table.rows.size(), 3u);
  EXPECT_EQ(table.object, (std::vector<std::size_t>{0, 0, 1}));
  EXPECT_EQ(table.labels, (std::vector<std::string>{"mug", "mug", "plate"}));
  EXPECT_NEAR(table.rows[0][0], 0.01f, 1e-5f);
  EXPECT_NEAR(table.rows[1][0], 0.005f, 1e-5f);
  EXPECT_NEAR(table.rows[2][0], 0.0f, 1e-5f);
  EXPECT_EQ(table.rows[0][1], 1.f);  // 27 points
  EXPECT_EQ(table.rows[1][1], 1.f);  // 18 points
  EXPECT_EQ(table.rows[2][1], 0.f);  // 9 points
  EXPECT_TRUE(table.failures.empty());
  EXPECT_GE(table.compute_microseconds, 0.0);
}

TEST(ComputeFeatureTable, ARejectedViewIsAFailureAndNoRow)
{
  const pcl_grasp::ObjectViews views = {{gridCloud(3, 0.f), gridCloud(2, 0.f)},
                                        {gridCloud(2, 0.f), gridCloud(3, 0.f)}};
  RejectingEstimator signature(18);
  const FeatureTable table =
      pcl_grasp::computeFeatureTable(views, {"mug", "plate"}, {"a.ply", "b.ply"}, signature);
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_EQ(table.object, (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(table.failures,
            (std::vector<std::string>{"a.ply view 1: too few points", "b.ply view 0: too few points"}));
}

TEST(ComputeFeatureTable, SizeMismatchIsAnInputError)
{
  const pcl_grasp::ObjectViews views = {{gridCloud(3, 0.f)}};
  MeanZEstimator signature;
  EXPECT_THROW(pcl_grasp::computeFeatureTable(views, {"mug", "plate"}, {"a", "b"}, signature),
               pcl_grasp::InputError);
  EXPECT_THROW(pcl_grasp::computeFeatureTable(views, {"mug"}, {}, signature),
               pcl_grasp::InputError);
}

TEST(EvaluateSplit, SeparableRowsArePerfect)
{
  const FeatureTable table = blobTable(4, 2, 1.0f, 0.05f, 1);
  // Objects 0..8 train (3 per class), 9..11 test (one per class).
  const EvaluationResult result =
      pcl_grasp::evaluateSplit(table, range(0, 9), table, range(9, 12), kClasses, linear());
  EXPECT_EQ(result.classes, kClasses);
  EXPECT_EQ(result.outcomes.size(), 6u);
  EXPECT_EQ(result.confusion.total(), 6u);
  for (const auto& outcome : result.outcomes) {
    EXPECT_GE(outcome.object, 9u);
    EXPECT_EQ(outcome.predicted, outcome.truth);
    EXPECT_EQ(outcome.margins.size(), kClasses.size());
  }
  expectPerfect(result);
}

TEST(EvaluateSplit, TestsTheOtherTableRows)
{
  // Training on one table, testing on another with three rows per object.
  const FeatureTable train = blobTable(4, 1, 1.0f, 0.05f, 1);
  const FeatureTable test = blobTable(4, 3, 1.0f, 0.05f, 2);
  const EvaluationResult result =
      pcl_grasp::evaluateSplit(train, range(0, 6), test, range(6, 12), kClasses, linear());
  EXPECT_EQ(result.outcomes.size(), 18u);
  expectPerfect(result);
}

TEST(EvaluateSplit, NoTrainingRowsIsAnInputError)
{
  const FeatureTable table = blobTable(2, 1, 1.0f, 0.05f, 1);
  EXPECT_THROW(pcl_grasp::evaluateSplit(table, {}, table, range(0, 6), kClasses, linear()),
               pcl_grasp::InputError);
}

TEST(EvaluateFolds, PoolsEveryFold)
{
  const FeatureTable table = blobTable(4, 2, 1.0f, 0.05f, 3);
  const std::vector<std::vector<std::size_t>> folds = {{0, 1, 2, 3, 4, 5}, {6, 7, 8, 9, 10, 11}};
  const EvaluationResult result =
      pcl_grasp::evaluateFolds(table, table, range(0, 12), folds, kClasses, linear());
  EXPECT_EQ(result.outcomes.size(), table.rows.size());
  EXPECT_EQ(result.confusion.total(), table.rows.size());
  expectPerfect(result);
  EXPECT_THROW(pcl_grasp::evaluateFolds(table, table, range(0, 12), {}, kClasses, linear()),
               pcl_grasp::ParameterError);
}

TEST(EvaluateSplit, ATruthOutsideTheClassesIsCorrectOnlyWhenUnknown)
{
  // Objects 0..11 are the three classes; 12..15 "other" rows at the common centre, negatives of
  // every SVM in training. Test: objects 9..11 (3 known rows) and 15 (2 other rows... one object).
  FeatureTable table = blobTable(4, 1, 1.0f, 0.05f, 4);
  std::mt19937 engine(5);
  std::normal_distribution<float> noise(0.f, 0.05f);
  for (std::size_t i = 12; i < 16; ++i)
    for (int v = 0; v < 2; ++v) {
      table.rows.push_back({1.f + noise(engine), 1.f + noise(engine), 1.f + noise(engine)});
      table.object.push_back(i);
      table.labels.push_back("other");
    }
  const auto train = range(0, 9);
  auto train_with_other = train;
  for (std::size_t i = 12; i < 15; ++i)
    train_with_other.push_back(i);
  const std::vector<std::size_t> test = {9, 10, 11, 15};

  SvmParameters rejecting = linear();
  rejecting.rejection_margin = -0.5;
  const EvaluationResult rejected =
      pcl_grasp::evaluateSplit(table, train_with_other, table, test, kClasses, rejecting);
  ASSERT_EQ(rejected.outcomes.size(), 5u);
  for (const auto& outcome : rejected.outcomes)
    EXPECT_EQ(outcome.predicted, outcome.truth == "other" ? "unknown" : outcome.truth);
  EXPECT_EQ(rejected.accuracy, 1.0);
  EXPECT_EQ(rejected.confusion.count("other", "unknown"), 2u);

  // Without rejection an "other" row gets some class, which is wrong.
  const EvaluationResult forced =
      pcl_grasp::evaluateSplit(table, train_with_other, table, test, kClasses, linear());
  EXPECT_DOUBLE_EQ(forced.accuracy, 3.0 / 5.0);
  EXPECT_DOUBLE_EQ(forced.object_accuracy, 3.0 / 4.0);

  // A known class rejected as unknown is wrong: a huge threshold rejects everything.
  SvmParameters reject_all = linear();
  reject_all.rejection_margin = 100.0;
  const EvaluationResult all_unknown =
      pcl_grasp::evaluateSplit(table, train_with_other, table, test, kClasses, reject_all);
  EXPECT_DOUBLE_EQ(all_unknown.accuracy, 2.0 / 5.0);
}

TEST(GridSearch, PicksTheFirstPointWithTheBestInnerAccuracy)
{
  // Overlapping classes: a tiny C underfits.
  const FeatureTable table = blobTable(6, 2, 1.0f, 0.3f, 6);
  const auto objects = range(0, 18);
  std::vector<std::vector<std::size_t>> folds(3);
  for (const auto i : objects)
    folds[(i / 3) % 3].push_back(i);
  ParameterGrid grid;
  grid.C = {0.0001, 0.01, 1, 100};
  std::vector<double> scores;
  for (const double C : grid.C)
    scores.push_back(
        pcl_grasp::evaluateFolds(table, table, objects, folds, kClasses, linear(C)).object_accuracy);
  std::size_t expected = 0;
  for (std::size_t i = 1; i < scores.size(); ++i)
    if (scores[i] > scores[expected])
      expected = i;
  ASSERT_LT(scores[0], scores[expected]) << "the tiny C should fail on this data";

  std::vector<std::pair<std::size_t, std::size_t>> calls;
  double best = -1.0;
  SvmParameters base = linear(5.0);
  base.probability = true;
  base.rejection_margin = -2.0;
  const SvmParameters chosen = pcl_grasp::gridSearch(
      table, objects, folds, kClasses, base, grid, &best,
      [&](std::size_t done, std::size_t total) { calls.emplace_back(done, total); });
  EXPECT_EQ(chosen.C, grid.C[expected]);
  EXPECT_DOUBLE_EQ(best, scores[expected]);
  EXPECT_TRUE(chosen.probability);  // base's other fields are kept
  EXPECT_EQ(chosen.rejection_margin, -2.0);
  EXPECT_EQ(chosen.kernel, SvmParameters::Kernel::linear);
  ASSERT_EQ(calls.size(), grid.C.size());
  for (std::size_t i = 0; i < calls.size(); ++i)
    EXPECT_EQ(calls[i], std::make_pair(i + 1, grid.C.size()));
}

TEST(GridSearch, TiesGoToTheEarlierPoint)
{
  const FeatureTable table = blobTable(4, 1, 1.0f, 0.05f, 7);
  const std::vector<std::vector<std::size_t>> folds = {range(0, 6), range(6, 12)};
  ParameterGrid grid;
  grid.C = {10, 1, 100};
  double best = 0.0;
  const SvmParameters chosen =
      pcl_grasp::gridSearch(table, range(0, 12), folds, kClasses, linear(), grid, &best);
  EXPECT_EQ(chosen.C, 10.0);
  EXPECT_EQ(best, 1.0);
}

TEST(GridSearch, LinearKernelIgnoresTheGammaGrid)
{
  const FeatureTable table = blobTable(4, 1, 1.0f, 0.05f, 8);
  const std::vector<std::vector<std::size_t>> folds = {range(0, 6), range(6, 12)};
  ParameterGrid grid;
  grid.C = {1, 10};
  grid.gamma_factor = {0.5, 1, 2};
  grid.degree = {2, 3};
  SvmParameters base = linear();
  base.gamma = 0.25;
  std::size_t calls = 0;
  const SvmParameters chosen = pcl_grasp::gridSearch(
      table, range(0, 12), folds, kClasses, base, grid, nullptr,
      [&](std::size_t, std::size_t total) {
        ++calls;
        EXPECT_EQ(total, 2u);
      });
  EXPECT_EQ(calls, grid.C.size());
  EXPECT_EQ(chosen.gamma, 0.25);
  EXPECT_EQ(chosen.degree, base.degree);
}

TEST(GridSearch, QuadraticKernelSearchesGammaInUnitsOfOneOverFeatures)
{
  const FeatureTable table = blobTable(4, 1, 1.0f, 0.05f, 9, 4);
  const std::vector<std::vector<std::size_t>> folds = {range(0, 6), range(6, 12)};
  ParameterGrid grid;
  grid.C = {1, 10};
  grid.gamma_factor = {2, 4};
  grid.degree = {2};
  SvmParameters base;
  base.kernel = SvmParameters::Kernel::quadratic;
  std::size_t calls = 0;
  const SvmParameters chosen =
      pcl_grasp::gridSearch(table, range(0, 12), folds, kClasses, base, grid, nullptr,
                            [&](std::size_t, std::size_t) { ++calls; });
  EXPECT_EQ(calls, 4u);
  EXPECT_TRUE(chosen.gamma == 0.5 || chosen.gamma == 1.0) << chosen.gamma;  // factor / 4
  EXPECT_EQ(chosen.degree, 2);
}

TEST(GridSearch, EmptyGridIsAParameterError)
{
  const FeatureTable table = blobTable(4, 1, 1.0f, 0.05f, 10);
  const std::vector<std::vector<std::size_t>> folds = {range(0, 6), range(6, 12)};
  ParameterGrid grid;
  grid.C.clear();
  EXPECT_THROW(pcl_grasp::gridSearch(table, range(0, 12), folds, kClasses, linear(), grid),
               pcl_grasp::ParameterError);
  ParameterGrid no_gamma;
  no_gamma.gamma_factor.clear();
  SvmParameters rbf;
  rbf.kernel = SvmParameters::Kernel::rbf;
  EXPECT_THROW(pcl_grasp::gridSearch(table, range(0, 12), folds, kClasses, rbf, no_gamma),
               pcl_grasp::ParameterError);
}
