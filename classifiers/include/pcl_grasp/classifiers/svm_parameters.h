#pragma once

#include <limits>
#include <string>

namespace pcl_grasp
{
/** Training and decision parameters of OneVsRestSvm (one binary libsvm C-SVC per class). */
struct SvmParameters
{
  enum class Kernel
  {
    linear,     ///< u'v
    quadratic,  ///< (gamma u'v + coef0)^degree: libsvm's polynomial kernel; the paper's best with
                ///< degree 2 and a bias (coef0 > 0). Other degrees are allowed for a grid search.
    rbf         ///< exp(-gamma |u - v|^2)
  };

  Kernel kernel = Kernel::quadratic;
  /** Soft-margin penalty, > 0. */
  double C = 1.0;
  /** Kernel scale of quadratic and rbf, >= 0; 0 means 1 / (number of features), which is then
   * written explicitly into the libsvm model. */
  double gamma = 0.0;
  /** Degree of the quadratic (polynomial) kernel, in [1, 10]. */
  int degree = 2;
  /** The bias of the quadratic kernel, finite (a homogeneous kernel with coef0 = 0 cannot model a
   * linear term). */
  double coef0 = 1.0;
  /** Also fit Platt probabilities (libsvm's internal 5-fold CV; slower training). */
  bool probability = false;
  /** Weight each positive class by n_negative / n_positive, so that the 1-against-2 split does not
   * bias every binary SVM towards "not this class". */
  bool class_weights = true;
  /** If the largest margin is below this, the prediction is "unknown" (rejected). -inf disables
   * it; otherwise finite. A value such as -0.5 rejects objects that every SVM puts clearly on its
   * negative side. Not used in training. */
  double rejection_margin = -std::numeric_limits<double>::infinity();
  /** Seed of rand(), which libsvm uses for the probability CV folds. */
  unsigned seed = 1;

  /** Throws ParameterError naming the first field out of range. */
  void
  validate() const;

  /** One line "kernel=quadratic C=1 gamma=0 degree=2 coef0=1 probability=false class_weights=true
   * rejection_margin=-inf seed=1", doubles at full precision in the "C" locale. */
  std::string
  toString() const;

  /** Parses toString's form; fields not given keep their defaults. Throws ParameterError naming
   * the field for an unknown field, a malformed value or a value out of range. */
  static SvmParameters
  fromString(const std::string& text);
};

/** "linear", "quadratic", "rbf". */
const char*
kernelName(SvmParameters::Kernel kernel);

/** The inverse of kernelName. Throws ParameterError listing the valid names. */
SvmParameters::Kernel
kernelFromName(const std::string& name);

}  // namespace pcl_grasp
