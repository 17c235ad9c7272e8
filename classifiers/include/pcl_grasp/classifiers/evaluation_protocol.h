#pragma once

#include <pcl_grasp/classifiers/cross_validation.h>
#include <pcl_grasp/classifiers/feature_table.h>
#include <pcl_grasp/classifiers/object_views.h>
#include <pcl_grasp/classifiers/svm_parameters.h>
#include <pcl_grasp/io/dataset_manifest.h>

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace pcl_grasp
{
/** How objects are split between training and testing.
 * - cv: stratified k-fold over dup groups, repeated with seeds seed, seed + 1, ...
 * - holdout: the paper's 3/4 - 1/4 split (stratified, groups kept whole), repeated likewise.
 * - source: leave one source out: each source is tested once by a model trained on the others. */
enum class SplitKind
{
  cv,
  holdout,
  source
};

const char*
toString(SplitKind kind);

/** Inverse of toString; ParameterError listing the valid names otherwise. */
SplitKind
parseSplitKind(const std::string& name);

/** One evaluation: which split, which views are tested, which kernel, and how its parameters
 * are chosen. The signature is fixed by the tables handed to runExperiment. */
struct ExperimentSpec
{
  SplitKind split = SplitKind::cv;
  /** The tested views of the testing objects: full, or partial (what a robot sees). Either way
   * the model trains on every view (full and partial) the data holds of the training objects. */
  ViewProtocol views = ViewProtocol::full;
  SvmParameters parameters;  ///< kernel and fixed fields; C, gamma, degree if grid is off
  std::vector<std::string> classes = {"bottle", "plate", "mug"};
  std::size_t folds = 4;
  std::size_t repeats = 1;
  unsigned seed = 1;
  /** Choose C, gamma, degree by an inner 3-fold CV on each training side (nested CV). */
  bool grid = true;
  ParameterGrid grid_values;
  /** Choose the rejection margin on each training side by the same inner 3-fold CV
   * (calibrateRejectionMargin), instead of parameters.rejection_margin. */
  bool calibrate_rejection = false;
};

/** The objects and their signature rows: object i is entries[i]; full and partial hold rows of
 * those objects. Objects whose label is not in the spec's classes are negatives in training and
 * count as correct in testing when rejected ("unknown"). */
struct ExperimentData
{
  std::vector<ManifestEntry> entries;
  FeatureTable full;
  FeatureTable partial;
  /** Rows of objects that are only ever trained on (generated objects), never tested: their
   * object indices are entries.size() and up. full and partial as above. */
  FeatureTable extra_full;
  FeatureTable extra_partial;
  /** Partial views tested apart, never trained on (mug views that do not show the handle:
   * handleVisibleInViews): with the partial views, each fold's model predicts those of its test
   * objects into the result's pooled.apart_outcomes. */
  FeatureTable apart_partial;
  /** When set, the partial views tested instead of `partial` (which then only trains): rows of
   * the same objects from another renderer, to measure a model on a simulator it was not trained
   * on. */
  std::optional<FeatureTable> tested_partial;
};

struct ExperimentResult
{
  ExperimentSpec spec;
  /** Pooled over every fold of every repeat. */
  EvaluationResult pooled;
  /** Row accuracy of each repeat (cv, holdout) or of the single pass (source). */
  std::vector<double> repeat_accuracy;
  /** The parameters used on each training side, in order (rejection_margin the calibrated one
   * with calibrate_rejection). */
  std::vector<SvmParameters> chosen;
};

ExperimentResult
runExperiment(const ExperimentData& data, const ExperimentSpec& spec,
              const std::function<void(std::size_t, std::size_t)>& progress = {});

/** Mean and sample standard deviation (0 for one value). */
std::pair<double, double>
meanAndDeviation(const std::vector<double>& values);

}  // namespace pcl_grasp
