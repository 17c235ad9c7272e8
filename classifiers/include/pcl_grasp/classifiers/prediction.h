#pragma once

#include <limits>
#include <string>
#include <vector>

namespace pcl_grasp
{
/** The label given to a rejected object. */
constexpr const char* kUnknownLabel = "unknown";

/** The outcome of OneVsRestSvm::predict. */
struct Prediction
{
  /** One of the classes, or kUnknownLabel if rejected. */
  std::string label;
  /** Signed distance-like decision value of each binary SVM, in classes() order; positive means
   * "this class". */
  std::vector<double> margins;
  /** Platt probability of "this class" for each binary SVM, in classes() order; empty unless the
   * model was trained with probability. One-vs-rest: they need not sum to 1. */
  std::vector<double> probabilities;
  bool rejected = false;
};

/** The paper's decision rule (Sec. II.C): if exactly one margin is positive, that class; if several
 * are, the largest ("most positive"); if none is, the least negative. The three cases are the same
 * thing, the class with the largest margin; a tie goes to the earlier class. Then, if the largest
 * margin is below rejection_margin, the label is kUnknownLabel and rejected is true (-inf disables
 * this). The returned prediction holds the margins and no probabilities.
 *
 * Throws InputError for no margins, a size differing from classes, or a NaN margin; ParameterError
 * for a NaN or +inf rejection_margin. */
Prediction
decideClass(const std::vector<double>& margins, const std::vector<std::string>& classes,
            double rejection_margin = -std::numeric_limits<double>::infinity());

}  // namespace pcl_grasp
