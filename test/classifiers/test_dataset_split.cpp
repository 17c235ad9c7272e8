#include <pcl_grasp/classifiers/dataset_split.h>
#include <pcl_grasp/core/errors.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

using pcl_grasp::ParameterError;

namespace
{
// 12 objects, 3 classes of 4, three shared dup groups (b1 and m1 of two, p1 of one): 10 groups.
const std::vector<std::string> kLabels = {"bottle", "bottle", "bottle", "bottle",
                                          "plate",  "plate",  "plate",  "plate",
                                          "mug",    "mug",    "mug",    "mug"};
const std::vector<std::string> kGroups = {"b1", "b1", "", "", "p1", "", "", "", "m1", "m1", "", ""};
constexpr std::size_t kNumGroups = 10;

std::size_t
foldOf(const std::vector<std::vector<std::size_t>>& folds, std::size_t index)
{
  for (std::size_t f = 0; f < folds.size(); ++f)
    if (std::count(folds[f].begin(), folds[f].end(), index))
      return f;
  return folds.size();
}
}  // namespace

TEST(StratifiedGroupKFold, EveryIndexIsInExactlyOneTestFold)
{
  for (std::size_t k : {2u, 3u, 4u}) {
    const auto folds = pcl_grasp::stratifiedGroupKFold(kLabels, kGroups, k, 1);
    ASSERT_EQ(folds.size(), k);
    std::vector<int> seen(kLabels.size(), 0);
    for (const auto& fold : folds) {
      EXPECT_FALSE(fold.empty());
      EXPECT_TRUE(std::is_sorted(fold.begin(), fold.end()));
      for (std::size_t i : fold) {
        ASSERT_LT(i, kLabels.size());
        ++seen[i];
      }
    }
    for (std::size_t i = 0; i < seen.size(); ++i)
      EXPECT_EQ(seen[i], 1) << "index " << i << ", k = " << k;
  }
}

TEST(StratifiedGroupKFold, KeepsEachDupGroupInOneFold)
{
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const auto folds = pcl_grasp::stratifiedGroupKFold(kLabels, kGroups, 3, seed);
    EXPECT_EQ(foldOf(folds, 0), foldOf(folds, 1)) << "seed " << seed;
    EXPECT_EQ(foldOf(folds, 8), foldOf(folds, 9)) << "seed " << seed;
  }
}

namespace
{
std::vector<int>
sortedClassCounts(const std::vector<std::vector<std::size_t>>& folds, const std::string& label)
{
  std::vector<int> counts;
  for (const auto& fold : folds)
    counts.push_back(static_cast<int>(std::count_if(
        fold.begin(), fold.end(), [&](std::size_t i) { return kLabels[i] == label; })));
  std::sort(counts.begin(), counts.end());
  return counts;
}
}  // namespace

TEST(StratifiedGroupKFold, BalancesClassesAsFarAsGroupsAllow)
{
  // Bottles and mugs are a pair plus two singletons, plates four singletons. 2 folds allow 2/2 and
  // 3 folds 2/1/1 for every class; 4 folds allow 1/1/1/1 for plates but only 2/1/1/0 for the
  // classes with a pair.
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const auto two = pcl_grasp::stratifiedGroupKFold(kLabels, kGroups, 2, seed);
    const auto three = pcl_grasp::stratifiedGroupKFold(kLabels, kGroups, 3, seed);
    const auto four = pcl_grasp::stratifiedGroupKFold(kLabels, kGroups, 4, seed);
    for (const std::string label : {"bottle", "plate", "mug"}) {
      EXPECT_EQ(sortedClassCounts(two, label), (std::vector<int>{2, 2}))
          << label << ", seed " << seed;
      EXPECT_EQ(sortedClassCounts(three, label), (std::vector<int>{1, 1, 2}))
          << label << ", seed " << seed;
      EXPECT_EQ(sortedClassCounts(four, label), label == "plate" ? (std::vector<int>{1, 1, 1, 1})
                                       : (std::vector<int>{0, 1, 1, 2}))
          << label << ", seed " << seed;
    }
  }
}

TEST(StratifiedGroupKFold, SameSeedSameFoldsOtherSeedOtherFolds)
{
  const auto a = pcl_grasp::stratifiedGroupKFold(kLabels, kGroups, 3, 7);
  const auto b = pcl_grasp::stratifiedGroupKFold(kLabels, kGroups, 3, 7);
  EXPECT_EQ(a, b);
  bool some_differ = false;
  for (unsigned seed = 8; seed < 18 && !some_differ; ++seed)
    some_differ = pcl_grasp::stratifiedGroupKFold(kLabels, kGroups, 3, seed) != a;
  EXPECT_TRUE(some_differ);
}

TEST(StratifiedGroupKFold, EmptyGroupIsItsOwnGroup)
{
  // Four objects without a group are four groups, so k = 4 works and puts one in each fold.
  const auto folds =
      pcl_grasp::stratifiedGroupKFold({"a", "a", "b", "b"}, {"", "", "", ""}, 4, 3);
  for (const auto& fold : folds)
    EXPECT_EQ(fold.size(), 1u);
}

TEST(StratifiedGroupKFold, RejectsBadK)
{
  EXPECT_THROW(pcl_grasp::stratifiedGroupKFold(kLabels, kGroups, 0, 1), ParameterError);
  EXPECT_THROW(pcl_grasp::stratifiedGroupKFold(kLabels, kGroups, 1, 1), ParameterError);
  EXPECT_THROW(pcl_grasp::stratifiedGroupKFold(kLabels, kGroups, kNumGroups + 1, 1),
               ParameterError);
  EXPECT_NO_THROW(pcl_grasp::stratifiedGroupKFold(kLabels, kGroups, kNumGroups, 1));
}

TEST(StratifiedGroupKFold, RejectsLabelsAndGroupsOfDifferentSizes)
{
  EXPECT_THROW(pcl_grasp::stratifiedGroupKFold({"a", "b", "c"}, {"", ""}, 2, 1), ParameterError);
}

TEST(HoldoutSplit, KeepsGroupsWholeAndEveryClassOnBothSides)
{
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const auto split = pcl_grasp::holdoutSplit(kLabels, kGroups, 0.25, seed);
    std::vector<std::size_t> all = split.train;
    all.insert(all.end(), split.test.begin(), split.test.end());
    std::sort(all.begin(), all.end());
    std::vector<std::size_t> expected(kLabels.size());
    for (std::size_t i = 0; i < expected.size(); ++i)
      expected[i] = i;
    EXPECT_EQ(all, expected) << "seed " << seed;
    const std::set<std::size_t> test(split.test.begin(), split.test.end());
    EXPECT_EQ(test.count(0), test.count(1)) << "seed " << seed;
    EXPECT_EQ(test.count(8), test.count(9)) << "seed " << seed;
    // A quarter of 4 is 1: every class has at least one object on each side.
    for (const std::string label : {"bottle", "plate", "mug"}) {
      const auto in_test = std::count_if(split.test.begin(), split.test.end(),
                                         [&](std::size_t i) { return kLabels[i] == label; });
      EXPECT_GE(in_test, 1) << label << ", seed " << seed;
      EXPECT_LE(in_test, 3) << label << ", seed " << seed;
    }
  }
}

TEST(HoldoutSplit, RejectsBadFractionOrTooFewGroups)
{
  EXPECT_THROW(pcl_grasp::holdoutSplit(kLabels, kGroups, 0.0, 1), ParameterError);
  EXPECT_THROW(pcl_grasp::holdoutSplit(kLabels, kGroups, 1.0, 1), ParameterError);
  EXPECT_THROW(pcl_grasp::holdoutSplit({"a", "a"}, {"g", "g"}, 0.5, 1), ParameterError);
}

TEST(SourceSplit, TestsExactlyTheNamedSources)
{
  const auto split = pcl_grasp::sourceSplit({"ycb", "kit", "ycb", "web", "kit"}, {"kit"});
  EXPECT_EQ(split.test, (std::vector<std::size_t>{1, 4}));
  EXPECT_EQ(split.train, (std::vector<std::size_t>{0, 2, 3}));
  const auto two = pcl_grasp::sourceSplit({"ycb", "kit", "ycb", "web", "kit"}, {"web", "ycb"});
  EXPECT_EQ(two.test, (std::vector<std::size_t>{0, 2, 3}));
  EXPECT_EQ(two.train, (std::vector<std::size_t>{1, 4}));
}

TEST(SourceSplit, RejectsUnknownEmptyOrAllSources)
{
  EXPECT_THROW(pcl_grasp::sourceSplit({"ycb", "kit"}, {"nope"}), ParameterError);
  EXPECT_THROW(pcl_grasp::sourceSplit({"ycb", "kit"}, {}), ParameterError);
  EXPECT_THROW(pcl_grasp::sourceSplit({"ycb", "kit"}, {"kit", "ycb"}), ParameterError);
}

TEST(ScorableForClasses, KeepsOkUnambiguousRowsOfTheClasses)
{
  std::vector<pcl_grasp::ManifestEntry> entries(5);
  entries[0].label = "mug", entries[0].quality = "ok";
  entries[1].label = "mug", entries[1].quality = "broken";
  entries[2].label = "plate", entries[2].quality = "ok", entries[2].ambiguous = true;
  entries[3].label = "other", entries[3].quality = "ok";
  entries[4].label = "bottle", entries[4].quality = "ok";
  for (std::size_t i = 0; i < entries.size(); ++i)
    entries[i].relative_path = std::to_string(i);
  const auto kept = pcl_grasp::scorableForClasses(entries, {"bottle", "plate", "mug"});
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept[0].relative_path, "0");
  EXPECT_EQ(kept[1].relative_path, "4");
  EXPECT_EQ(pcl_grasp::manifestLabels(kept), (std::vector<std::string>{"mug", "bottle"}));
}
