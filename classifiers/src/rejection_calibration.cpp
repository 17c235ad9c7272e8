#include <pcl_grasp/classifiers/rejection_calibration.h>

#include <pcl_grasp/core/errors.h>

#include <algorithm>
#include <limits>

namespace pcl_grasp
{
namespace
{
struct ScoredView
{
  double largest_margin;
  bool known;          ///< truth is one of the classes
  bool right_class;    ///< known and the largest margin is the truth's class
};

}  // namespace

RejectionCalibration
calibrateRejectionMargin(const std::vector<RowOutcome>& outcomes,
                         const std::vector<std::string>& classes)
{
  std::vector<ScoredView> views;
  views.reserve(outcomes.size());
  std::size_t known = 0, other = 0;
  for (const auto& outcome : outcomes) {
    if (outcome.margins.size() != classes.size())
      throw InputError("calibrateRejectionMargin: an outcome has " +
                       std::to_string(outcome.margins.size()) + " margins for " +
                       std::to_string(classes.size()) + " classes");
    const auto best = std::max_element(outcome.margins.begin(), outcome.margins.end());
    const auto truth = std::find(classes.begin(), classes.end(), outcome.truth);
    const bool is_known = truth != classes.end();
    views.push_back({*best, is_known,
                     is_known && (best - outcome.margins.begin()) == (truth - classes.begin())});
    ++(is_known ? known : other);
  }
  if (known == 0)
    throw InputError("calibrateRejectionMargin: no view of the classes");
  std::sort(views.begin(), views.end(),
            [](const ScoredView& a, const ScoredView& b) { return a.largest_margin < b.largest_margin; });

  // Sweep the margin upwards through the sorted views: passing a view rejects it.
  std::size_t right = 0;
  for (const auto& view : views)
    right += view.right_class;
  std::size_t rejected_other = 0;
  const auto score = [&](std::size_t right_known, std::size_t rejected) {
    const double known_accuracy = static_cast<double>(right_known) / static_cast<double>(known);
    const double other_rejection =
        other == 0 ? 1.0 : static_cast<double>(rejected) / static_cast<double>(other);
    return 0.5 * (known_accuracy + other_rejection);
  };
  RejectionCalibration best;
  best.known_views = known;
  best.other_views = other;
  best.margin = views.front().largest_margin - 1.0;
  best.balanced_accuracy = score(right, 0);
  best.known_accuracy = static_cast<double>(right) / static_cast<double>(known);
  best.other_rejection = other == 0 ? 1.0 : 0.0;
  for (std::size_t i = 0; i < views.size(); ++i) {
    right -= views[i].right_class;
    rejected_other += !views[i].known;
    // Only between two different margins can a threshold separate them.
    if (i + 1 < views.size() && views[i + 1].largest_margin == views[i].largest_margin)
      continue;
    const double balanced = score(right, rejected_other);
    if (balanced > best.balanced_accuracy) {
      best.balanced_accuracy = balanced;
      best.margin = i + 1 < views.size()
                        ? 0.5 * (views[i].largest_margin + views[i + 1].largest_margin)
                        : views[i].largest_margin + 1.0;
      best.known_accuracy = static_cast<double>(right) / static_cast<double>(known);
      best.other_rejection =
          other == 0 ? 1.0 : static_cast<double>(rejected_other) / static_cast<double>(other);
    }
  }
  return best;
}

RejectionCalibration
calibrateRejectionMargin(const FeatureTable& train_table, const FeatureTable& test_table,
                         const std::vector<std::size_t>& objects,
                         const std::vector<std::vector<std::size_t>>& folds,
                         const std::vector<std::string>& classes,
                         const SvmParameters& parameters)
{
  if (folds.empty())
    throw ParameterError("calibrateRejectionMargin: no folds");
  SvmParameters unrejected = parameters;
  unrejected.rejection_margin = -std::numeric_limits<double>::infinity();
  EvaluationAccumulator accumulator(classes, /*training_error=*/false);
  for (const auto& fold : folds)
    accumulator.addSplit(train_table, complementOf(objects, fold), test_table, fold, unrejected);
  return calibrateRejectionMargin(accumulator.result().outcomes, classes);
}

}  // namespace pcl_grasp
