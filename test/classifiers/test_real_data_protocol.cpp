#include <pcl_grasp/classifiers/real_data_protocol.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

using namespace pcl_grasp;

namespace
{
// Features (bottle, plate, mug, real, other): the mesh classes sit on their own axis; the real
// views carry a fourth column that no mesh view has (a sensor's look), so only real training rows
// tell the model what a real view of each class looks like; other objects have the fifth.
const std::vector<float> kBottle = {1, 0, 0, 0, 0}, kPlate = {0, 1, 0, 0, 0},
                         kMug = {0, 0, 1, 0, 0}, kOther = {0, 0, 0, 0, 1};

std::vector<float>
jitter(std::vector<float> row, int k)
{
  row[k % 3] += 0.01f * static_cast<float>(k % 5);
  return row;
}

/** 4 mesh objects per class, 3 rows each, and 2 mesh "other" objects at the origin. */
ExperimentData
meshData(bool with_other)
{
  ExperimentData data;
  const std::vector<std::pair<std::string, std::vector<float>>> classes = {
      {"bottle", kBottle}, {"plate", kPlate}, {"mug", kMug}};
  for (const auto& [label, centre] : classes)
    for (int i = 0; i < 4; ++i) {
      ManifestEntry e;
      e.relative_path = label + std::to_string(i) + ".ply";
      e.label = label;
      data.entries.push_back(e);
    }
  if (with_other)
    for (int i = 0; i < 2; ++i) {
      ManifestEntry e;
      e.relative_path = "other" + std::to_string(i) + ".ply";
      e.label = "other";
      data.entries.push_back(e);
    }
  data.full.entry_names = {"a", "b", "c", "d", "e"};
  for (std::size_t o = 0; o < data.entries.size(); ++o)
    for (int k = 0; k < 3; ++k) {
      const auto& label = data.entries[o].label;
      std::vector<float> row = label == "bottle"  ? kBottle
                               : label == "plate" ? kPlate
                               : label == "mug"   ? kMug
                                                  : kOther;
      data.full.rows.push_back(jitter(row, static_cast<int>(o * 3 + k)));
      data.full.object.push_back(o);
      data.full.labels.push_back(label);
    }
  return data;
}

RealSegmentEntry
entry(const std::string& instance, const std::string& label, bool ambiguous = false)
{
  RealSegmentEntry e;
  e.set = instance.substr(0, instance.find('/'));
  e.instance_key = instance;
  e.file = instance + "_" + label + ".pcd";
  e.label = label;
  e.ambiguous = ambiguous;
  return e;
}

/** Real views: two real bottles at (0, 0.8, 0.2, 1, 0), which meshes alone call a plate; a mug
 * with 3 handle views, 2 hidden-handle views placed where the real bottles are (trained as mugs
 * they would turn the bottles into mugs) and an ambiguous view; a second mug; two other objects. */
RealViewRows
realRows()
{
  RealViewRows real;
  real.entry_names = {"a", "b", "c", "d", "e"};
  const std::vector<float> real_bottle = {0, 0.8f, 0.2f, 1, 0}, real_mug = {0, 0, 1, 1, 0},
                           real_other = {0, 0, 0, 1, 1};
  auto add = [&](const RealSegmentEntry& e, const std::vector<float>& row, int n) {
    for (int k = 0; k < n; ++k) {
      real.entries.push_back(e);
      real.rows.push_back(jitter(row, k));
    }
  };
  add(entry("views/bottle_1", "bottle"), real_bottle, 3);
  add(entry("segments/bottle_2", "bottle"), real_bottle, 2);
  add(entry("views/mug_1", "mug"), real_mug, 3);
  add(entry("views/mug_1", "mug_hidden_handle"), real_bottle, 2);
  add(entry("views/mug_1", "mug", true), real_bottle, 1);
  add(entry("views/mug_2", "mug"), real_mug, 2);
  add(entry("views/ball_1", "other"), real_other, 2);
  add(entry("views/box_1", "other"), real_other, 2);
  return real;
}

RealDataSpec
linearSpec(bool with_other)
{
  RealDataSpec spec;
  spec.parameters.kernel = SvmParameters::Kernel::linear;
  spec.parameters.C = 100;
  spec.with_other = with_other;
  if (with_other)
    spec.parameters.rejection_margin = 0.0;
  spec.grid = false;
  return spec;
}
}  // namespace

TEST(RealDataProtocol, TrainingAndTestRowsFollowTheLabels)
{
  const std::vector<std::string> classes = {"bottle", "plate", "mug"};
  EXPECT_TRUE(isRealTrainingRow(entry("v/a", "mug"), classes, false));
  EXPECT_FALSE(isRealTrainingRow(entry("v/a", "mug_hidden_handle"), classes, true));
  EXPECT_FALSE(isRealTrainingRow(entry("v/a", "bottle", true), classes, true));
  EXPECT_FALSE(isRealTrainingRow(entry("v/a", "other"), classes, false));
  EXPECT_TRUE(isRealTrainingRow(entry("v/a", "other"), classes, true));
  EXPECT_TRUE(isRealTestRow(entry("v/a", "mug_hidden_handle"), classes, false));
  EXPECT_FALSE(isRealTestRow(entry("v/a", "mug_hidden_handle", true), classes, false));
  EXPECT_FALSE(isRealTestRow(entry("v/a", "other"), classes, false));
  EXPECT_TRUE(isRealTestRow(entry("v/a", "other"), classes, true));
}

TEST(RealDataProtocol, NoInstanceTrainsItsOwnTestAndHiddenHandlesNeverTrainAsMugs)
{
  const auto meshes = meshData(true);
  const auto real = realRows();
  for (const bool with_other : {false, true}) {
    const auto spec = linearSpec(with_other);
    for (const std::string tested : {"views/bottle_1", "views/mug_1", "views/ball_1"}) {
      const FeatureTable table = realTrainingTable(meshes, real, spec, tested);
      std::size_t real_rows = 0;
      std::set<std::size_t> real_objects;
      for (std::size_t r = 0; r < table.rows.size(); ++r) {
        if (table.rows[r][3] == 0.f)
          continue;  // a mesh row
        ++real_rows;
        real_objects.insert(table.object[r]);
        EXPECT_LT(table.object[r], meshes.entries.size() + 6);
        EXPECT_GE(table.object[r], meshes.entries.size());
        // No hidden-handle view (they sit at the real bottles' place) is labelled mug.
        if (table.labels[r] == "mug")
          EXPECT_GE(table.rows[r][2], 1.f) << tested;
      }
      const std::size_t own = tested == "views/bottle_1" ? 3 : tested == "views/mug_1" ? 3
                              : with_other                ? 2
                                                          : 0;
      // bottles 5, handle mugs 5, others 4 with --other; minus the tested instance's own.
      EXPECT_EQ(real_rows, 5 + 5 + (with_other ? 4u : 0u) - own) << tested;
      EXPECT_EQ(table.rows.size(), meshes.full.rows.size() + real_rows);
      // The tested instance's object index is not among them.
      const std::size_t tested_object =
          meshes.entries.size() + (tested == "views/bottle_1" ? 0 : tested == "views/mug_1" ? 2 : 4);
      EXPECT_EQ(real_objects.count(tested_object), 0u) << tested;
    }
  }
  // At most one view per instance: bottle_2 and mug_2 (2 views) and mug_1 (3 handle views) give
  // one each, evenly spaced from the first.
  auto capped = linearSpec(false);
  capped.max_views_per_instance = 1;
  const FeatureTable one = realTrainingTable(meshes, real, capped, "views/bottle_1");
  EXPECT_EQ(one.rows.size(), meshes.full.rows.size() + 3);
  capped.max_views_per_instance = 2;
  EXPECT_EQ(realTrainingTable(meshes, real, capped, "views/bottle_1").rows.size(),
            meshes.full.rows.size() + 6);
  auto off = linearSpec(false);
  off.real_training = false;
  EXPECT_EQ(realTrainingTable(meshes, real, off, "").rows.size(), meshes.full.rows.size());
}

TEST(RealDataProtocol, RealTrainingRowsOfOtherInstancesTeachTheRealLook)
{
  const auto real = realRows();
  for (const bool real_training : {true, false}) {
    auto spec = linearSpec(false);
    spec.real_training = real_training;
    const auto result = runRealDataProtocol(meshData(false), real, spec);
    // bottle_1, bottle_2, mug_1, mug_2 tested (not the others without --other; the ambiguous
    // view never).
    ASSERT_EQ(result.models.size(), real_training ? 4u : 1u);
    if (real_training) {
      EXPECT_EQ(result.models[0].instance, "views/bottle_1");
      EXPECT_EQ(result.models[0].real_training_rows, 2u + 5u);
      EXPECT_EQ(result.models[2].instance, "views/mug_1");
      EXPECT_EQ(result.models[2].real_training_rows, 5u + 2u);
    }
    else
      EXPECT_EQ(result.models[0].real_training_rows, 0u);
    ASSERT_EQ(result.outcomes.size(), 12u);
    const auto pooled = scoreRealOutcomes(result, real, spec.classes);
    EXPECT_EQ(pooled.class_total, 10u);
    EXPECT_EQ(pooled.total, 10u);
    EXPECT_EQ(pooled.other_total, 0u);
    std::size_t hidden = 0;
    for (const auto& [answer, n] : pooled.hidden_handle)
      hidden += n;
    EXPECT_EQ(hidden, 2u);
    // Each real bottle is known from the other real bottle; meshes alone call them plates (the
    // real mugs, on the mesh mugs' axis, are right either way).
    EXPECT_EQ(pooled.class_correct, real_training ? 10u : 5u);
    const auto segments = scoreRealOutcomes(result, real, spec.classes, "segments");
    EXPECT_EQ(segments.class_total, 2u);
    EXPECT_EQ(segments.class_correct, real_training ? 2u : 0u);
    EXPECT_TRUE(segments.hidden_handle.empty());
    if (real_training)
      EXPECT_EQ(pooled.hidden_handle.at("bottle"), 2u);  // they look like the real bottles
  }
}

TEST(RealDataProtocol, OtherObjectsAreRightOnlyWhenRejected)
{
  const auto real = realRows();
  const auto result = runRealDataProtocol(meshData(true), real, linearSpec(true));
  ASSERT_EQ(result.models.size(), 6u);  // bottle_1, bottle_2, mug_1, mug_2, ball_1, box_1
  const auto pooled = scoreRealOutcomes(result, real, {"bottle", "plate", "mug"});
  EXPECT_EQ(pooled.other_total, 4u);
  EXPECT_EQ(pooled.class_total, 10u);
  EXPECT_EQ(pooled.total, 14u);
  // Each real other object is rejected: the mesh others and the other real one train it.
  EXPECT_EQ(pooled.other_correct, 4u);
  EXPECT_EQ(pooled.class_correct, 10u);
}

TEST(RealDataProtocol, TheNestedGridSearchRunsOverObjectsAndInstances)
{
  const auto meshes = meshData(false);
  const auto real = realRows();
  auto spec = linearSpec(false);
  const FeatureTable train = realTrainingTable(meshes, real, spec, "views/mug_1");
  const auto folds = objectAndInstanceFolds(meshes, real, train, 3, 7);
  ASSERT_EQ(folds.size(), 3u);
  std::vector<std::size_t> all;
  for (const auto& f : folds)
    all.insert(all.end(), f.begin(), f.end());
  std::sort(all.begin(), all.end());
  // 12 mesh objects, then bottle_1 (12), bottle_2 (13) and mug_2 (15); mug_1 (14) is tested.
  std::vector<std::size_t> expected(14);
  for (std::size_t i = 0; i < expected.size(); ++i)
    expected[i] = i;
  expected.push_back(15);
  EXPECT_EQ(all, expected);
  spec.grid = true;
  const auto result = runRealDataProtocol(meshes, real, spec);
  EXPECT_EQ(result.outcomes.size(), 12u);
  // Each training side has its own search: the same as gridSearch over that side's folds.
  ASSERT_EQ(result.models.size(), 4u);
  for (const auto& m : result.models) {
    const FeatureTable side = realTrainingTable(meshes, real, spec, m.instance);
    EXPECT_EQ(m.training_rows, side.rows.size());
    std::vector<std::size_t> objects = side.object;
    std::sort(objects.begin(), objects.end());
    objects.erase(std::unique(objects.begin(), objects.end()), objects.end());
    const SvmParameters expected_parameters =
        gridSearch(side, objects, objectAndInstanceFolds(meshes, real, side, 3, spec.seed + 1000),
                   spec.classes, spec.parameters, spec.grid_values);
    EXPECT_EQ(m.parameters.toString(), expected_parameters.toString()) << m.instance;
  }
}
