#pragma once

#include <pcl_grasp/classifiers/cross_validation.h>
#include <pcl_grasp/classifiers/evaluation_protocol.h>
#include <pcl_grasp/classifiers/feature_table.h>
#include <pcl_grasp/classifiers/real_segments.h>
#include <pcl_grasp/classifiers/svm_parameters.h>
#include <pcl_grasp/features/signature_estimator.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace pcl_grasp
{
/** Signature rows of real views: rows[i] is entries[i]'s, empty where the file could not be read
 * or the signature rejected the view (failures then names it). */
struct RealViewRows
{
  std::vector<RealSegmentEntry> entries;
  std::vector<std::vector<float>> rows;
  std::vector<std::string> failures;
  std::vector<std::string> entry_names;  ///< the signature's column names
};

/** Loads every entry (loadRealSegment), lets set_camera change its sensor origin (the apps'
 * --sensor-origin policy), then prepareForSignature and the signature, as at run time. An
 * InputError of one view is a failure of that view; other errors propagate. */
RealViewRows
computeRealViewRows(const std::vector<RealSegmentEntry>& entries, SignatureEstimator& signature,
                    const ViewPreprocessing& preprocessing,
                    const std::function<void(pcl::PointCloud<pcl::PointXYZ>&)>& set_camera = {},
                    const std::function<void(std::size_t, std::size_t)>& progress = {});

/** A real view that may train: not ambiguous, not a mug with a hidden handle (a view without a
 * handle is no mug example), its label one of classes, or "other" when with_other. */
bool
isRealTrainingRow(const RealSegmentEntry& entry, const std::vector<std::string>& classes,
                  bool with_other);

/** A real view that is scored: not ambiguous, and a class label, a mug with a hidden handle
 * (reported apart) or, when with_other, "other" (right only when rejected as unknown). */
bool
isRealTestRow(const RealSegmentEntry& entry, const std::vector<std::string>& classes,
              bool with_other);

/** How the by-instance real-data protocol trains. */
struct RealDataSpec
{
  SvmParameters parameters;  ///< kernel, rejection margin; C, gamma, degree when grid is off
  std::vector<std::string> classes = {"bottle", "plate", "mug"};
  /** Real "other" views train as negatives and are tested (the meshes' other objects come with
   * the ExperimentData handed in). */
  bool with_other = false;
  /** false: one model on the meshes alone tests every instance (the baseline). */
  bool real_training = true;
  /** At most this many training views of each real instance (evenly spaced in manifest order),
   * so that one object seen 120 times does not outweigh the meshes; 0: all. */
  std::size_t max_views_per_instance = 0;
  bool grid = true;  ///< nested grid search on each training side
  /** With with_other: the rejection margin chosen by the same inner folds
   * (calibrateRejectionMargin) instead of parameters.rejection_margin. */
  bool calibrate_rejection = false;
  ParameterGrid grid_values;
  std::size_t inner_folds = 3;
  unsigned seed = 1;
};

/** The decision on one tested real view (index into RealViewRows::entries). */
struct RealOutcome
{
  std::size_t row = 0;
  std::string predicted;
};

/** One training side: the instance it tested and what it was trained on. */
struct RealInstanceModel
{
  std::string instance;  ///< "" for the single meshes-only model
  SvmParameters parameters;
  std::size_t training_rows = 0;
  std::size_t real_training_rows = 0;
};

struct RealDataResult
{
  std::vector<RealOutcome> outcomes;
  std::vector<RealInstanceModel> models;
};

/** The training side of one tested instance: every row of meshes (full, partial, extra_full,
 * extra_partial), then the training rows (isRealTrainingRow) of every real instance other than
 * test_instance (none if real_training is false). The real rows of the k-th instance (in the
 * order instances first appear in real.entries) get object index B + k, B above every mesh and
 * extra object index. */
FeatureTable
realTrainingTable(const ExperimentData& meshes, const RealViewRows& real, const RealDataSpec& spec,
                  const std::string& test_instance);

/** Stratified group k-fold (stratifiedGroupKFold) over the training units of train: each mesh
 * object (its dup group kept whole) and each real instance with rows in train (one group, labelled
 * by its first row). Folds hold object indices of train; generated extras are in no fold, so they
 * always train. Without real rows: the folds of stratifiedGroupKFold over meshes.entries. */
std::vector<std::vector<std::size_t>>
objectAndInstanceFolds(const ExperimentData& meshes, const RealViewRows& real,
                       const FeatureTable& train, std::size_t k, unsigned seed);

/** By instance: each instance with a test row (isRealTestRow) is tested by a model trained on
 * realTrainingTable(…, that instance), C, gamma and degree chosen by an inner stratified group
 * k-fold grid search over the mesh objects (dup groups kept whole) and the other real instances
 * (generated extras always train), as the mesh protocols do. A physical object is never on both
 * sides. Views whose row is empty are tested as "error". */
RealDataResult
runRealDataProtocol(const ExperimentData& meshes, const RealViewRows& real,
                    const RealDataSpec& spec,
                    const std::function<void(std::size_t, std::size_t)>& progress = {});

/** Counts of one group of tested real views. */
struct RealDataScore
{
  std::size_t correct = 0, total = 0;  ///< class views (and other views, if any were tested)
  std::size_t class_correct = 0, class_total = 0;  ///< class views alone
  std::size_t other_correct = 0, other_total = 0;  ///< other views: correct when unknown
  /** Mugs with a hidden handle, by answer (mug, bottle, plate, unknown, error). */
  std::map<std::string, std::size_t> hidden_handle;
};

/** Scores outcomes whose entry's set is set_name ("" for all sets pooled). */
RealDataScore
scoreRealOutcomes(const RealDataResult& result, const RealViewRows& real,
                  const std::vector<std::string>& classes, const std::string& set_name = "");

}  // namespace pcl_grasp
