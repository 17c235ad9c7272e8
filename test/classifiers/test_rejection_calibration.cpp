#include <pcl_grasp/classifiers/rejection_calibration.h>
#include <pcl_grasp/core/errors.h>

#include <gtest/gtest.h>

#include <string>
#include <vector>

using pcl_grasp::RowOutcome;

namespace
{
const std::vector<std::string> kClasses = {"bottle", "mug"};

RowOutcome
outcome(const std::string& truth, double bottle, double mug)
{
  return {0, truth, "", {bottle, mug}};
}

/** The brute-force reference: the balanced accuracy of a margin on the outcomes. */
double
balanced(const std::vector<RowOutcome>& outcomes, double margin)
{
  double known = 0, right = 0, other = 0, rejected = 0;
  for (const auto& o : outcomes) {
    const bool mug = o.margins[1] > o.margins[0];
    const double best = mug ? o.margins[1] : o.margins[0];
    if (o.truth == "other") {
      ++other;
      rejected += best < margin;
    }
    else {
      ++known;
      right += best >= margin && (mug ? "mug" : "bottle") == o.truth;
    }
  }
  return 0.5 * (right / known + (other > 0 ? rejected / other : 1.0));
}

}  // namespace

TEST(RejectionCalibration, SeparableOtherViewsAreAllRejectedAndNoKnownOne)
{
  const std::vector<RowOutcome> outcomes = {
      outcome("bottle", 1.0, -1.0), outcome("mug", -1.0, 0.5), outcome("other", -0.5, -0.8),
      outcome("other", -0.2, -0.9), outcome("bottle", 0.3, -0.1)};
  const auto c = pcl_grasp::calibrateRejectionMargin(outcomes, kClasses);
  // Largest margins sorted: -0.5, -0.2 (other), 0.3, 0.5, 1.0 (known): halfway between -0.2 and 0.3.
  EXPECT_DOUBLE_EQ(c.margin, 0.05);
  EXPECT_DOUBLE_EQ(c.known_accuracy, 1.0);
  EXPECT_DOUBLE_EQ(c.other_rejection, 1.0);
  EXPECT_DOUBLE_EQ(c.balanced_accuracy, 1.0);
  EXPECT_EQ(c.known_views, 3u);
  EXPECT_EQ(c.other_views, 2u);
}

TEST(RejectionCalibration, TheChosenMarginIsTheBestOfEveryThresholdOnRandomOutcomes)
{
  std::srand(3);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<RowOutcome> outcomes;
    const char* truths[] = {"bottle", "mug", "other"};
    for (int i = 0; i < 30; ++i)
      outcomes.push_back(outcome(truths[std::rand() % 3], (std::rand() % 200 - 100) / 50.0,
                                 (std::rand() % 200 - 100) / 50.0));
    const auto c = pcl_grasp::calibrateRejectionMargin(outcomes, kClasses);
    EXPECT_DOUBLE_EQ(c.balanced_accuracy, balanced(outcomes, c.margin));
    for (double m = -3.0; m <= 3.0; m += 0.01)
      EXPECT_LE(balanced(outcomes, m), c.balanced_accuracy + 1e-12) << "trial " << trial << " m " << m;
  }
}

TEST(RejectionCalibration, WithoutOtherViewsNothingIsRejected)
{
  const std::vector<RowOutcome> outcomes = {outcome("bottle", 1.0, -1.0),
                                            outcome("mug", -1.0, -0.5)};
  const auto c = pcl_grasp::calibrateRejectionMargin(outcomes, kClasses);
  EXPECT_LT(c.margin, -0.5);
  EXPECT_DOUBLE_EQ(c.known_accuracy, 1.0);
}

TEST(RejectionCalibration, BadOutcomesAreErrors)
{
  EXPECT_THROW(pcl_grasp::calibrateRejectionMargin({outcome("other", 0.0, 0.0)}, kClasses),
               pcl_grasp::InputError);
  EXPECT_THROW(pcl_grasp::calibrateRejectionMargin({RowOutcome{0, "mug", "", {1.0}}}, kClasses),
               pcl_grasp::InputError);
}
