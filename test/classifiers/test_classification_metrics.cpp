#include <pcl_grasp/classifiers/classification_metrics.h>

#include <gtest/gtest.h>

#include <string>
#include <vector>

using pcl_grasp::BinaryMetricsAccumulator;
using pcl_grasp::ConfusionMatrix;

TEST(ConfusionMatrix, CountsEachPairExactly)
{
  ConfusionMatrix m({"bottle", "mug"});
  m.add("bottle", "bottle");
  m.add("bottle", "bottle");
  m.add("bottle", "mug");
  m.add("mug", "mug");
  EXPECT_EQ(m.count("bottle", "bottle"), 2u);
  EXPECT_EQ(m.count("bottle", "mug"), 1u);
  EXPECT_EQ(m.count("mug", "bottle"), 0u);
  EXPECT_EQ(m.count("mug", "mug"), 1u);
  EXPECT_EQ(m.count("plate", "bottle"), 0u);  // a label never met
  EXPECT_EQ(m.total(), 4u);
}

TEST(ConfusionMatrix, LabelsAreTheGivenOnesThenOthersInOrderOfFirstAppearance)
{
  ConfusionMatrix m({"bottle", "plate", "mug"});
  m.add("other", "unknown");
  m.add("bottle", "error");
  m.add("other", "mug");
  const std::vector<std::string> expected = {"bottle", "plate", "mug", "other", "unknown", "error"};
  EXPECT_EQ(m.labels(), expected);
}

TEST(ConfusionMatrix, MergeAddsCountsAndMergesLabels)
{
  ConfusionMatrix a({"bottle", "mug"});
  a.add("bottle", "bottle");
  a.add("mug", "bottle");
  ConfusionMatrix b({"mug", "plate"});
  b.add("mug", "bottle");
  b.add("plate", "unknown");
  b.add("mug", "mug");
  a.merge(b);
  const std::vector<std::string> expected = {"bottle", "mug", "plate", "unknown"};
  EXPECT_EQ(a.labels(), expected);
  EXPECT_EQ(a.count("bottle", "bottle"), 1u);
  EXPECT_EQ(a.count("mug", "bottle"), 2u);
  EXPECT_EQ(a.count("mug", "mug"), 1u);
  EXPECT_EQ(a.count("plate", "unknown"), 1u);
  EXPECT_EQ(a.total(), 5u);
}

TEST(ConfusionMatrix, AccuracyIsDiagonalOverTotal)
{
  ConfusionMatrix m({"bottle", "plate", "mug"});
  m.add("bottle", "bottle");
  m.add("plate", "plate");
  m.add("mug", "bottle");
  m.add("other", "unknown");
  EXPECT_DOUBLE_EQ(m.accuracy(), 2.0 / 4.0);
}

TEST(ConfusionMatrix, AccuracyCountsAnAliasAsCorrect)
{
  ConfusionMatrix m({"bottle", "plate", "mug"});
  m.add("bottle", "bottle");
  m.add("plate", "plate");
  m.add("mug", "bottle");
  m.add("other", "unknown");
  m.add("other", "mug");
  m.add("mug", "unknown");  // the alias is only for "other"
  EXPECT_DOUBLE_EQ(m.accuracy({{"other", "unknown"}}), 3.0 / 6.0);
  EXPECT_DOUBLE_EQ(m.accuracy(), 2.0 / 6.0);
}

TEST(ConfusionMatrix, AccuracyOfAnEmptyMatrixIsZero)
{
  EXPECT_EQ(ConfusionMatrix({"bottle", "mug"}).accuracy(), 0.0);
}

TEST(ConfusionMatrix, MarkdownOfTwoByTwo)
{
  ConfusionMatrix m({"bottle", "mug"});
  m.add("bottle", "bottle");
  m.add("bottle", "mug");
  m.add("bottle", "mug");
  m.add("mug", "bottle");
  m.add("mug", "mug");
  m.add("mug", "mug");
  m.add("mug", "mug");
  EXPECT_EQ(m.toMarkdown(), "| true \\ predicted | bottle | mug |\n"
                            "|---|---|---|\n"
                            "| bottle | 1 | 2 |\n"
                            "| mug | 1 | 3 |\n");
}

TEST(BinaryMetricsAccumulator, ExactFiguresOnAHandMadeList)
{
  BinaryMetricsAccumulator a;
  // Training: one wrong positive, one wrong negative out of four.
  a.addTrain(true, 1.0);
  a.addTrain(false, 0.5);
  a.addTrain(false, -1.0);
  a.addTrain(true, -0.2);
  // Testing: TP, FN, FP, TN, TP, FN (a zero margin is not positive).
  a.addTest(true, 1.0);
  a.addTest(true, -0.5);
  a.addTest(false, 0.3);
  a.addTest(false, -1.0);
  a.addTest(true, 2.0);
  a.addTest(true, 0.0);
  const auto m = a.metrics();
  EXPECT_DOUBLE_EQ(m.train_error, 2.0 / 4.0);
  EXPECT_DOUBLE_EQ(m.test_error, 3.0 / 6.0);
  EXPECT_DOUBLE_EQ(m.precision, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(m.recall, 2.0 / 4.0);
  const double p = 2.0 / 3.0, r = 0.5;
  EXPECT_DOUBLE_EQ(m.f1, 2.0 * p * r / (p + r));
}

TEST(BinaryMetricsAccumulator, NoPositivesGiveZeroNotNan)
{
  BinaryMetricsAccumulator none;  // nothing at all
  auto m = none.metrics();
  EXPECT_EQ(m.train_error, 0.0);
  EXPECT_EQ(m.test_error, 0.0);
  EXPECT_EQ(m.precision, 0.0);
  EXPECT_EQ(m.recall, 0.0);
  EXPECT_EQ(m.f1, 0.0);

  BinaryMetricsAccumulator negatives;  // no positive truth, nothing predicted positive
  negatives.addTest(false, -1.0);
  negatives.addTest(false, -2.0);
  m = negatives.metrics();
  EXPECT_EQ(m.test_error, 0.0);
  EXPECT_EQ(m.precision, 0.0);
  EXPECT_EQ(m.recall, 0.0);
  EXPECT_EQ(m.f1, 0.0);

  BinaryMetricsAccumulator missed;  // positives exist but none is predicted positive
  missed.addTest(true, -1.0);
  missed.addTest(false, -1.0);
  m = missed.metrics();
  EXPECT_DOUBLE_EQ(m.test_error, 0.5);
  EXPECT_EQ(m.precision, 0.0);
  EXPECT_EQ(m.recall, 0.0);
  EXPECT_EQ(m.f1, 0.0);
}

TEST(BinaryMetricsAccumulator, MergeEqualsAccumulatingEverything)
{
  BinaryMetricsAccumulator a, b, all;
  const std::vector<std::pair<bool, double>> first = {{true, 1.0}, {false, 0.5}, {true, -1.0}};
  const std::vector<std::pair<bool, double>> second = {{false, -1.0}, {true, 0.2}};
  for (const auto& [t, v] : first) {
    a.addTest(t, v);
    a.addTrain(t, -v);
    all.addTest(t, v);
    all.addTrain(t, -v);
  }
  for (const auto& [t, v] : second) {
    b.addTest(t, v);
    b.addTrain(t, v);
    all.addTest(t, v);
    all.addTrain(t, v);
  }
  a.merge(b);
  const auto m = a.metrics(), e = all.metrics();
  EXPECT_DOUBLE_EQ(m.train_error, e.train_error);
  EXPECT_DOUBLE_EQ(m.test_error, e.test_error);
  EXPECT_DOUBLE_EQ(m.precision, e.precision);
  EXPECT_DOUBLE_EQ(m.recall, e.recall);
  EXPECT_DOUBLE_EQ(m.f1, e.f1);
  EXPECT_DOUBLE_EQ(m.test_error, 2.0 / 5.0);  // (true,-1) and (false,0.5)
}
