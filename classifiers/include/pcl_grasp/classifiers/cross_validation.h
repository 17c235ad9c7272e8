#pragma once

#include <pcl_grasp/classifiers/classification_metrics.h>
#include <pcl_grasp/classifiers/feature_table.h>
#include <pcl_grasp/classifiers/svm_parameters.h>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace pcl_grasp
{
/** One tested row: which object, the truth, the decision and the margins. */
struct RowOutcome
{
  std::size_t object = 0;
  std::string truth;
  std::string predicted;
  std::vector<double> margins;
};

/** What a split or a set of folds gave. */
struct EvaluationResult
{
  std::vector<std::string> classes;
  ConfusionMatrix confusion;
  /** Per class, in classes order (the paper's Table 2 columns). */
  std::vector<BinaryMetrics> per_class;
  std::vector<RowOutcome> outcomes;
  /** Correct / tested rows; a truth outside classes counts as correct when rejected. */
  double accuracy = 0.0;
  /** Rows tested apart (a mug view that does not show the handle): predicted by the same models,
   * counted in none of the figures above. */
  std::vector<RowOutcome> apart_outcomes;
  /** Accuracy per object: an object's views each vote; the share of objects whose views are all
   * correct is not used, this is the mean over objects of their views' accuracy. */
  double object_accuracy = 0.0;
};

/** Pools the outcomes of one or more train/test splits into one EvaluationResult. */
class EvaluationAccumulator
{
public:
  /** training_error = false skips the margins of the training rows (the Table 2 training error
   * stays 0): a grid search needs only the test outcomes, and those predictions cost as much as
   * the tests'. */
  explicit EvaluationAccumulator(const std::vector<std::string>& classes,
                                 bool training_error = true);

  /** Trains on train_table's rows of train_objects, tests on test_table's rows of test_objects,
   * and, if given, predicts apart_table's rows of test_objects into apart_outcomes. */
  void
  addSplit(const FeatureTable& train_table, const std::vector<std::size_t>& train_objects,
           const FeatureTable& test_table, const std::vector<std::size_t>& test_objects,
           const SvmParameters& parameters, const FeatureTable* apart_table = nullptr);

  /** Adds every outcome and count of other (same classes). */
  void
  merge(const EvaluationAccumulator& other);

  EvaluationResult
  result() const;

private:
  std::vector<std::string> classes_;
  bool training_error_;
  std::vector<BinaryMetricsAccumulator> per_class_;
  ConfusionMatrix confusion_;
  std::vector<RowOutcome> outcomes_;
  std::vector<RowOutcome> apart_outcomes_;
};

/** Trains on train_table's rows of train_objects and tests on test_table's rows of test_objects
 * (the two tables may hold different views of the same objects, e.g. full views to train and
 * partial views to test). Training rows whose label is not in classes are negatives for every SVM
 * (the "other" objects when rejection is evaluated). */
EvaluationResult
evaluateSplit(const FeatureTable& train_table, const std::vector<std::size_t>& train_objects,
              const FeatureTable& test_table, const std::vector<std::size_t>& test_objects,
              const std::vector<std::string>& classes, const SvmParameters& parameters);

/** evaluateSplit over folds (test-object sets; each fold trains on every other object in
 * all_objects), the results pooled. */
EvaluationResult
evaluateFolds(const FeatureTable& train_table, const FeatureTable& test_table,
              const std::vector<std::size_t>& all_objects,
              const std::vector<std::vector<std::size_t>>& folds,
              const std::vector<std::string>& classes, const SvmParameters& parameters);

/** The indices of all that are not in removed, in all's order: a fold's training side. */
std::vector<std::size_t>
complementOf(const std::vector<std::size_t>& all, const std::vector<std::size_t>& removed);

/** The hyper-parameter grid of a kernel: C for all, gamma for quadratic and rbf (as multiples of
 * 1 / number of features), degree for quadratic. */
struct ParameterGrid
{
  std::vector<double> C = {0.1, 1, 10, 100};
  std::vector<double> gamma_factor = {0.25, 1, 4};
  std::vector<int> degree = {2};
};

/** The grid point with the best inner cross-validated accuracy (ties: the earlier point, in the
 * grid's order) among parameters with the kernel of base; the result keeps base's other fields.
 * inner_folds are folds over objects (indices into the tables' objects). progress, if given, is
 * called after each grid point with (done, total). */
SvmParameters
gridSearch(const FeatureTable& table, const std::vector<std::size_t>& objects,
           const std::vector<std::vector<std::size_t>>& inner_folds,
           const std::vector<std::string>& classes, const SvmParameters& base,
           const ParameterGrid& grid, double* best_accuracy = nullptr,
           const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace pcl_grasp
