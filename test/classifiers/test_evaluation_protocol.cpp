#include <pcl_grasp/classifiers/dataset_split.h>
#include <pcl_grasp/classifiers/evaluation_protocol.h>
#include <pcl_grasp/core/errors.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>
#include <string>
#include <vector>

using pcl_grasp::ExperimentData;
using pcl_grasp::ExperimentResult;
using pcl_grasp::ExperimentSpec;
using pcl_grasp::FeatureTable;
using pcl_grasp::SplitKind;
using pcl_grasp::SvmParameters;
using pcl_grasp::ViewProtocol;

namespace
{
const std::vector<std::string> kClasses = {"bottle", "plate", "mug"};

/** rows_per_object rows of each object; class c's rows sit around 1 + e_(offset + c). */
FeatureTable
blobRows(const std::vector<pcl_grasp::ManifestEntry>& entries, std::size_t rows_per_object,
         std::size_t offset, unsigned seed)
{
  std::mt19937 engine(seed);
  std::normal_distribution<float> noise(0.f, 0.05f);
  FeatureTable table;
  for (int d = 0; d < 6; ++d)
    table.entry_names.push_back("f" + std::to_string(d));
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const std::size_t c =
        std::find(kClasses.begin(), kClasses.end(), entries[i].label) - kClasses.begin();
    for (std::size_t v = 0; v < rows_per_object; ++v) {
      std::vector<float> row(6, 1.f);
      row[offset + c] += 1.f;
      for (auto& value : row)
        value += noise(engine);
      table.rows.push_back(row);
      table.object.push_back(i);
      table.labels.push_back(entries[i].label);
    }
  }
  return table;
}

/** 4 objects per class (object i has class i % 3), each its own dup group; sources "a" for the
 * first two of each class, "b" for the others. Full rows: 2 per object around 1 + e_c; partial
 * rows: 3 per object around 1 + e_(3 + c), so that only a model trained on partial rows too can
 * classify them. */
ExperimentData
makeData()
{
  ExperimentData data;
  for (std::size_t i = 0; i < 12; ++i) {
    pcl_grasp::ManifestEntry e;
    e.label = kClasses[i % 3];
    e.relative_path = "objects/" + e.label + std::to_string(i) + ".ply";
    e.path = "/data/" + e.relative_path;
    e.dup_group = "g" + std::to_string(i);
    e.source = i / 3 < 2 ? "a" : "b";
    e.quality = "ok";
    data.entries.push_back(e);
  }
  data.full = blobRows(data.entries, 2, 0, 1);
  data.partial = blobRows(data.entries, 3, 3, 2);
  return data;
}

ExperimentSpec
fixedLinear(SplitKind split)
{
  ExperimentSpec spec;
  spec.split = split;
  spec.parameters.kernel = SvmParameters::Kernel::linear;
  spec.grid = false;
  spec.folds = 2;
  return spec;
}

}  // namespace

TEST(SplitKind, NamesRoundTrip)
{
  for (const SplitKind kind : {SplitKind::cv, SplitKind::holdout, SplitKind::source})
    EXPECT_EQ(pcl_grasp::parseSplitKind(pcl_grasp::toString(kind)), kind);
  EXPECT_STREQ(pcl_grasp::toString(SplitKind::holdout), "holdout");
}

TEST(SplitKind, UnknownNameIsAParameterErrorNamingIt)
{
  try {
    pcl_grasp::parseSplitKind("loo");
    FAIL() << "no exception";
  }
  catch (const pcl_grasp::ParameterError& error) {
    EXPECT_NE(std::string(error.what()).find("'loo'"), std::string::npos) << error.what();
  }
}

TEST(MeanAndDeviation, SampleStandardDeviation)
{
  const auto [mean, deviation] = pcl_grasp::meanAndDeviation({1.0, 2.0, 3.0, 4.0});
  EXPECT_DOUBLE_EQ(mean, 2.5);
  EXPECT_DOUBLE_EQ(deviation, std::sqrt(5.0 / 3.0));
  EXPECT_EQ(pcl_grasp::meanAndDeviation({0.7}), std::make_pair(0.7, 0.0));
  EXPECT_EQ(pcl_grasp::meanAndDeviation({}), std::make_pair(0.0, 0.0));
}

TEST(RunExperiment, RepeatedCrossValidation)
{
  const ExperimentData data = makeData();
  ExperimentSpec spec = fixedLinear(SplitKind::cv);
  spec.repeats = 2;
  std::vector<std::pair<std::size_t, std::size_t>> calls;
  const ExperimentResult result = pcl_grasp::runExperiment(
      data, spec, [&](std::size_t d, std::size_t t) { calls.emplace_back(d, t); });
  ASSERT_EQ(result.repeat_accuracy.size(), 2u);
  EXPECT_EQ(result.repeat_accuracy[0], 1.0);
  EXPECT_EQ(result.repeat_accuracy[1], 1.0);
  EXPECT_EQ(result.chosen.size(), 4u);
  for (const auto& p : result.chosen)
    EXPECT_EQ(p.C, spec.parameters.C);
  // Each repeat tests every object once.
  EXPECT_EQ(result.pooled.outcomes.size(), 2 * data.full.rows.size());
  EXPECT_EQ(result.pooled.accuracy, 1.0);
  EXPECT_EQ(result.spec.split, SplitKind::cv);
  ASSERT_EQ(calls.size(), 4u);
  EXPECT_EQ(calls.back(), std::make_pair(std::size_t{4}, std::size_t{4}));
}

TEST(RunExperiment, GridSearchPicksFromTheGrid)
{
  const ExperimentData data = makeData();
  ExperimentSpec spec = fixedLinear(SplitKind::cv);
  spec.grid = true;
  spec.grid_values.C = {0.5, 2};
  const ExperimentResult result = pcl_grasp::runExperiment(data, spec);
  ASSERT_EQ(result.chosen.size(), 2u);
  for (const auto& p : result.chosen)
    EXPECT_TRUE(p.C == 0.5 || p.C == 2.0) << p.C;
  EXPECT_EQ(result.pooled.accuracy, 1.0);
}

TEST(RunExperiment, HoldoutTestsTheHoldoutObjects)
{
  const ExperimentData data = makeData();
  ExperimentSpec spec = fixedLinear(SplitKind::holdout);
  const ExperimentResult result = pcl_grasp::runExperiment(data, spec);
  const auto split = pcl_grasp::holdoutSplit(pcl_grasp::manifestLabels(data.entries),
                                             pcl_grasp::manifestGroups(data.entries), 0.25,
                                             spec.seed);
  ASSERT_EQ(result.repeat_accuracy.size(), 1u);
  EXPECT_EQ(result.chosen.size(), 1u);
  EXPECT_EQ(result.pooled.outcomes.size(), 2 * split.test.size());
  for (const auto& outcome : result.pooled.outcomes)
    EXPECT_TRUE(std::binary_search(split.test.begin(), split.test.end(), outcome.object));
  EXPECT_EQ(result.pooled.accuracy, 1.0);
}

TEST(RunExperiment, SourceSplitTestsEachSourceOnce)
{
  const ExperimentData data = makeData();
  ExperimentSpec spec = fixedLinear(SplitKind::source);
  spec.repeats = 3;  // ignored: each source is tested once
  const ExperimentResult result = pcl_grasp::runExperiment(data, spec);
  EXPECT_EQ(result.repeat_accuracy.size(), 1u);
  EXPECT_EQ(result.chosen.size(), 2u);
  EXPECT_EQ(result.pooled.outcomes.size(), data.full.rows.size());
  EXPECT_EQ(result.pooled.accuracy, 1.0);
}

TEST(RunExperiment, SourceSplitNeedsTwoSources)
{
  ExperimentData data = makeData();
  for (auto& e : data.entries)
    e.source = "a";
  EXPECT_THROW(pcl_grasp::runExperiment(data, fixedLinear(SplitKind::source)),
               pcl_grasp::ParameterError);
}

TEST(RunExperiment, PartialViewsTrainOnBothAndTestOnPartialRows)
{
  const ExperimentData data = makeData();
  ExperimentSpec spec = fixedLinear(SplitKind::cv);
  spec.views = ViewProtocol::partial;
  const ExperimentResult result = pcl_grasp::runExperiment(data, spec);
  EXPECT_EQ(result.pooled.outcomes.size(), data.partial.rows.size());
  // The partial rows live in other coordinates than the full ones: only a model trained on
  // partial rows classifies them.
  EXPECT_EQ(result.pooled.accuracy, 1.0);
}

TEST(RunExperiment, TestedPartialRowsAreTestedInsteadOfTrainingOnes)
{
  ExperimentData data = makeData();
  // Tested rows from "another renderer": 5 per object, in yet other coordinates (1 + e_c, the
  // full rows' place, but labelled by the next class), so that a model trained on full and
  // partial rows gets every one wrong; the training partial rows are not tested.
  FeatureTable tested = blobRows(data.entries, 5, 0, 3);
  for (auto& label : tested.labels) {
    const auto c = std::find(kClasses.begin(), kClasses.end(), label) - kClasses.begin();
    label = kClasses[(c + 1) % 3];
  }
  data.tested_partial = tested;
  ExperimentSpec spec = fixedLinear(SplitKind::cv);
  spec.views = ViewProtocol::partial;
  const ExperimentResult result = pcl_grasp::runExperiment(data, spec);
  EXPECT_EQ(result.pooled.outcomes.size(), tested.rows.size());
  EXPECT_EQ(result.pooled.accuracy, 0.0);
  // Full views ignore it.
  spec.views = ViewProtocol::full;
  EXPECT_EQ(pcl_grasp::runExperiment(data, spec).pooled.outcomes.size(), data.full.rows.size());
}

TEST(RunExperiment, ZeroRepeatsIsAParameterError)
{
  ExperimentSpec spec = fixedLinear(SplitKind::cv);
  spec.repeats = 0;
  EXPECT_THROW(pcl_grasp::runExperiment(makeData(), spec), pcl_grasp::ParameterError);
}

TEST(RunExperiment, NoObjectsIsAnInputError)
{
  EXPECT_THROW(pcl_grasp::runExperiment(ExperimentData{}, fixedLinear(SplitKind::cv)),
               pcl_grasp::InputError);
}

TEST(RunExperiment, ExtraRowsTrainButAreNeverTested)
{
  ExperimentData data = makeData();
  // Three generated objects (indices 12..14), one per class, in the full rows' coordinates.
  std::vector<pcl_grasp::ManifestEntry> generated(3);
  for (std::size_t c = 0; c < 3; ++c)
    generated[c].label = kClasses[c];
  data.extra_full = blobRows(generated, 2, 0, 3);
  for (auto& object : data.extra_full.object)
    object += data.entries.size();
  const ExperimentResult result = pcl_grasp::runExperiment(data, fixedLinear(SplitKind::cv));
  EXPECT_EQ(result.pooled.outcomes.size(), data.full.rows.size());
  for (const auto& outcome : result.pooled.outcomes)
    EXPECT_LT(outcome.object, data.entries.size());
  EXPECT_EQ(result.pooled.accuracy, 1.0);
}

TEST(RunExperiment, AnExtraRowOfATestedObjectIsAnInputError)
{
  ExperimentData data = makeData();
  data.extra_full = blobRows({data.entries[0]}, 1, 0, 3);  // object index 0: a tested object
  EXPECT_THROW(pcl_grasp::runExperiment(data, fixedLinear(SplitKind::cv)), pcl_grasp::InputError);
}
