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
  /** full: train and test on full views. partial: train on full and partial views of the
   * training objects, test on the partial views of the testing objects (what a robot sees). */
  ViewProtocol views = ViewProtocol::full;
  SvmParameters parameters;  ///< kernel and fixed fields; C, gamma, degree if grid is off
  std::vector<std::string> classes = {"bottle", "plate", "mug"};
  std::size_t folds = 4;
  std::size_t repeats = 1;
  unsigned seed = 1;
  /** Choose C, gamma, degree by an inner 3-fold CV on each training side (nested CV). */
  bool grid = true;
  ParameterGrid grid_values;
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
  /** The parameters used on each training side, in order. */
  std::vector<SvmParameters> chosen;
};

ExperimentResult
runExperiment(const ExperimentData& data, const ExperimentSpec& spec,
              const std::function<void(std::size_t, std::size_t)>& progress = {});

/** Mean and sample standard deviation (0 for one value). */
std::pair<double, double>
meanAndDeviation(const std::vector<double>& values);

}  // namespace pcl_grasp
