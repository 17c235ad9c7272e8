#include <pcl_grasp/classifiers/cross_validation.h>

#include <pcl_grasp/classifiers/one_vs_rest_svm.h>
#include <pcl_grasp/classifiers/prediction.h>
#include <pcl_grasp/core/errors.h>

#include <algorithm>
#include <map>
#include <unordered_set>

namespace pcl_grasp
{
namespace
{
bool
isCorrect(const std::string& truth, const std::string& predicted,
          const std::vector<std::string>& classes)
{
  const bool known = std::find(classes.begin(), classes.end(), truth) != classes.end();
  return known ? predicted == truth : predicted == kUnknownLabel;
}

}  // namespace

std::vector<std::size_t>
complementOf(const std::vector<std::size_t>& all, const std::vector<std::size_t>& removed)
{
  const std::unordered_set<std::size_t> skip(removed.begin(), removed.end());
  std::vector<std::size_t> kept;
  for (const auto index : all)
    if (skip.count(index) == 0)
      kept.push_back(index);
  return kept;
}

EvaluationAccumulator::EvaluationAccumulator(const std::vector<std::string>& classes,
                                             bool training_error)
  : classes_(classes), training_error_(training_error), per_class_(classes.size()),
    confusion_(classes)
{}

void
EvaluationAccumulator::addSplit(const FeatureTable& train_table,
                                const std::vector<std::size_t>& train_objects,
                                const FeatureTable& test_table,
                                const std::vector<std::size_t>& test_objects,
                                const SvmParameters& parameters, const FeatureTable* apart_table)
{
  const FeatureTable train = train_table.subset(train_objects);
  const FeatureTable test = test_table.subset(test_objects);
  if (train.rows.empty())
    throw InputError("evaluateSplit: no training rows");
  OneVsRestSvm svm;
  svm.train(train.rows, train.labels, classes_, parameters);
  for (std::size_t i = 0; training_error_ && i < train.rows.size(); ++i) {
    const auto margins = svm.decisionValues(train.rows[i]);
    for (std::size_t c = 0; c < classes_.size(); ++c)
      per_class_[c].addTrain(train.labels[i] == classes_[c], margins[c]);
  }
  for (std::size_t i = 0; i < test.rows.size(); ++i) {
    const Prediction prediction = svm.predict(test.rows[i]);
    for (std::size_t c = 0; c < classes_.size(); ++c)
      per_class_[c].addTest(test.labels[i] == classes_[c], prediction.margins[c]);
    confusion_.add(test.labels[i], prediction.label);
    outcomes_.push_back({test.object[i], test.labels[i], prediction.label, prediction.margins});
  }
  if (!apart_table)
    return;
  const FeatureTable apart = apart_table->subset(test_objects);
  for (std::size_t i = 0; i < apart.rows.size(); ++i) {
    const Prediction prediction = svm.predict(apart.rows[i]);
    apart_outcomes_.push_back(
        {apart.object[i], apart.labels[i], prediction.label, prediction.margins});
  }
}

void
EvaluationAccumulator::merge(const EvaluationAccumulator& other)
{
  if (other.classes_ != classes_)
    throw InputError("EvaluationAccumulator: cannot merge results of different classes");
  for (std::size_t c = 0; c < classes_.size(); ++c)
    per_class_[c].merge(other.per_class_[c]);
  confusion_.merge(other.confusion_);
  outcomes_.insert(outcomes_.end(), other.outcomes_.begin(), other.outcomes_.end());
  apart_outcomes_.insert(apart_outcomes_.end(), other.apart_outcomes_.begin(),
                         other.apart_outcomes_.end());
}

EvaluationResult
EvaluationAccumulator::result() const
{
  EvaluationResult result;
  result.classes = classes_;
  result.confusion = confusion_;
  result.outcomes = outcomes_;
  result.apart_outcomes = apart_outcomes_;
  for (const auto& accumulator : per_class_)
    result.per_class.push_back(accumulator.metrics());
  std::size_t correct = 0;
  std::map<std::size_t, std::pair<std::size_t, std::size_t>> per_object;
  for (const auto& outcome : result.outcomes) {
    const bool ok = isCorrect(outcome.truth, outcome.predicted, classes_);
    correct += ok ? 1 : 0;
    auto& counts = per_object[outcome.object];
    counts.first += ok ? 1 : 0;
    ++counts.second;
  }
  if (!result.outcomes.empty())
    result.accuracy = static_cast<double>(correct) / static_cast<double>(result.outcomes.size());
  double object_sum = 0.0;
  for (const auto& [object, counts] : per_object)
    object_sum += static_cast<double>(counts.first) / static_cast<double>(counts.second);
  if (!per_object.empty())
    result.object_accuracy = object_sum / static_cast<double>(per_object.size());
  return result;
}

EvaluationResult
evaluateSplit(const FeatureTable& train_table, const std::vector<std::size_t>& train_objects,
              const FeatureTable& test_table, const std::vector<std::size_t>& test_objects,
              const std::vector<std::string>& classes, const SvmParameters& parameters)
{
  EvaluationAccumulator accumulator(classes);
  accumulator.addSplit(train_table, train_objects, test_table, test_objects, parameters);
  return accumulator.result();
}

EvaluationResult
evaluateFolds(const FeatureTable& train_table, const FeatureTable& test_table,
              const std::vector<std::size_t>& all_objects,
              const std::vector<std::vector<std::size_t>>& folds,
              const std::vector<std::string>& classes, const SvmParameters& parameters)
{
  if (folds.empty())
    throw ParameterError("evaluateFolds: no folds");
  EvaluationAccumulator accumulator(classes);
  for (const auto& fold : folds)
    accumulator.addSplit(train_table, complementOf(all_objects, fold), test_table, fold, parameters);
  return accumulator.result();
}

SvmParameters
gridSearch(const FeatureTable& table, const std::vector<std::size_t>& objects,
           const std::vector<std::vector<std::size_t>>& inner_folds,
           const std::vector<std::string>& classes, const SvmParameters& base,
           const ParameterGrid& grid, double* best_accuracy,
           const std::function<void(std::size_t, std::size_t)>& progress)
{
  if (grid.C.empty())
    throw ParameterError("gridSearch: empty C grid");
  const bool uses_gamma = base.kernel != SvmParameters::Kernel::linear;
  const bool uses_degree = base.kernel == SvmParameters::Kernel::quadratic;
  const std::vector<double> gammas = uses_gamma ? grid.gamma_factor : std::vector<double>{0.0};
  const std::vector<int> degrees = uses_degree ? grid.degree : std::vector<int>{base.degree};
  if (gammas.empty() || degrees.empty())
    throw ParameterError("gridSearch: empty gamma or degree grid");
  const double unit_gamma =
      table.entry_names.empty() ? 1.0 : 1.0 / static_cast<double>(table.entry_names.size());

  std::vector<SvmParameters> points;
  for (const int degree : degrees)
    for (const double gamma : gammas)
      for (const double C : grid.C) {
        SvmParameters p = base;
        p.C = C;
        p.gamma = uses_gamma ? gamma * unit_gamma : base.gamma;
        p.degree = degree;
        p.probability = false;  // the search compares decisions only
        points.push_back(p);
      }

  if (inner_folds.empty())
    throw ParameterError("evaluateFolds: no folds");
  SvmParameters best = base;
  double best_score = -1.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    EvaluationAccumulator accumulator(classes, /*training_error=*/false);
    for (const auto& fold : inner_folds)
      accumulator.addSplit(table, complementOf(objects, fold), table, fold, points[i]);
    const EvaluationResult result = accumulator.result();
    // Mean over objects, so that an object with many views does not outweigh one with few.
    if (result.object_accuracy > best_score) {
      best_score = result.object_accuracy;
      best = points[i];
      best.probability = base.probability;
    }
    if (progress)
      progress(i + 1, points.size());
  }
  if (best_accuracy)
    *best_accuracy = best_score;
  return best;
}

}  // namespace pcl_grasp
