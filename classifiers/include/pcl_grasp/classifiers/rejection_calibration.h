#pragma once

#include <pcl_grasp/classifiers/cross_validation.h>

#include <cstddef>
#include <string>
#include <vector>

namespace pcl_grasp
{
/** The rejection margin chosen on held-out outcomes, and what it gave on them. */
struct RejectionCalibration
{
  /** Below this largest margin a view is "unknown" (SvmParameters::rejection_margin). */
  double margin = 0.0;
  /** Views of the classes answered with their class (a rejected one counts as wrong). */
  double known_accuracy = 0.0;
  /** Views of objects outside the classes answered "unknown". */
  double other_rejection = 0.0;
  /** (known_accuracy + other_rejection) / 2: what the margin maximises. */
  double balanced_accuracy = 0.0;
  std::size_t known_views = 0;
  std::size_t other_views = 0;
};

/** Chooses the rejection margin that maximises the balanced accuracy of outcomes (known views
 * answered right and other views rejected, each weighted half, so that the figure does not depend
 * on how many other objects the data set holds). outcomes must come from models that did not see
 * those views (cross-validation); a truth outside classes is an "other" view.
 *
 * Every candidate lies halfway between two consecutive largest margins of the outcomes; of equally
 * good margins the lowest is kept (the fewest known views rejected). With no other view, the
 * margin is the lowest candidate below every known view's largest margin.
 *
 * Throws InputError for no known view or margins whose size differs from classes. */
RejectionCalibration
calibrateRejectionMargin(const std::vector<RowOutcome>& outcomes,
                         const std::vector<std::string>& classes);

/** Calibrates on out-of-fold outcomes: for each fold, a model trained on train_table's rows of
 * the other objects (objects without the fold) predicts test_table's rows of the fold's objects
 * (the two tables may hold different views, e.g. full and partial to train, partial to test).
 * parameters.rejection_margin is ignored. */
RejectionCalibration
calibrateRejectionMargin(const FeatureTable& train_table, const FeatureTable& test_table,
                         const std::vector<std::size_t>& objects,
                         const std::vector<std::vector<std::size_t>>& folds,
                         const std::vector<std::string>& classes,
                         const SvmParameters& parameters);

}  // namespace pcl_grasp
