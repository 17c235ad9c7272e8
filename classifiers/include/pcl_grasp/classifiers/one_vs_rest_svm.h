#pragma once

#include <pcl_grasp/classifiers/feature_scaling.h>
#include <pcl_grasp/classifiers/prediction.h>
#include <pcl_grasp/classifiers/svm_parameters.h>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace pcl_grasp
{
/** One binary libsvm C-SVC per class (the paper's three SVMs), trained on the same rows with the
 * class relabelled +1 and every other row -1, behind one classifier.
 *
 * The rows are scaled (FeatureScaling, learned on the training rows) before training and
 * prediction. Each SVM's decision value is oriented by svm_get_labels so that a positive margin
 * always means "this class", whichever label libsvm met first. predict applies decideClass.
 *
 * libsvm is an implementation detail (PIMPL): this header does not include it.
 *
 * Thread safety: predict, decisionValues and the getters are const and may run concurrently;
 * train, save and load touch process-wide state (rand(), libsvm's print function, the C locale
 * during libsvm's file I/O) and must not run concurrently with each other or with code that uses
 * those. */
class OneVsRestSvm
{
public:
  using Ptr = std::shared_ptr<OneVsRestSvm>;
  using ConstPtr = std::shared_ptr<const OneVsRestSvm>;

  OneVsRestSvm();
  ~OneVsRestSvm();
  OneVsRestSvm(OneVsRestSvm&&) noexcept;
  OneVsRestSvm&
  operator=(OneVsRestSvm&&) noexcept;
  OneVsRestSvm(const OneVsRestSvm&) = delete;
  OneVsRestSvm&
  operator=(const OneVsRestSvm&) = delete;

  /** Trains one SVM per entry of classes (in that order, which is the order of the margins).
   * Rows whose label is not in classes (e.g. "other") are negatives for every SVM.
   *
   * Throws InputError for no rows, rows of different or zero size, a non-finite value, or a label
   * count differing from the row count; ParameterError for invalid parameters (including libsvm's
   * svm_check_parameter message), fewer than two classes, an empty, duplicate, reserved
   * ("unknown") or non-file-safe class name (allowed: letters, digits, '_', '-'), or a class with no
   * positive or no negative row. On error the previous model is kept. */
  void
  train(const std::vector<std::vector<float>>& rows, const std::vector<std::string>& labels,
        const std::vector<std::string>& classes, const SvmParameters& parameters = {});

  bool
  isTrained() const;

  /** The margins of every class and the decision (decideClass with the parameters'
   * rejection_margin), plus probabilities if trained with them. Throws ModelError before
   * train/load; InputError for a row whose size is not numFeatures() or with a NaN/inf value. */
  Prediction
  predict(const std::vector<float>& row) const;

  /** The margins alone, in classes() order (errors as predict). */
  std::vector<double>
  decisionValues(const std::vector<float>& row) const;

  /** Empty before train/load. */
  const std::vector<std::string>&
  classes() const;

  const SvmParameters&
  parameters() const;

  /** Changes only rejection_margin (which training does not use). Throws ParameterError for NaN
   * or +inf. */
  void
  setRejectionMargin(double rejection_margin);

  const FeatureScaling&
  scaling() const;

  /** Row size expected by predict; 0 before train/load. */
  std::size_t
  numFeatures() const;

  /** Writes "<class>.svm" per class (libsvm's own format), "scaling.txt" and "parameters.txt"
   * into folder, creating it if needed. The process locale is the same afterwards. Throws
   * ModelError before train/load or if a file cannot be written. */
  void
  save(const std::string& folder) const;

  /** Reads what save wrote. Every file is validated before libsvm parses it, so a missing,
   * truncated or garbage file is a ModelError naming it, never a crash. On error the previous
   * model is kept. */
  void
  load(const std::string& folder);

  static constexpr const char* kParametersFile = "parameters.txt";
  static constexpr const char* kScalingFile = "scaling.txt";
  static constexpr const char* kModelExtension = ".svm";

  static const char*
  getClassName()
  {
    return "OneVsRestSvm";
  }

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pcl_grasp
