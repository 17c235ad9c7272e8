#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace pcl_grasp
{
/** One binary SVM's figures, as in the paper's Table 2: errors of the sign of its margin against
 * "is this class", and precision, recall and F1 of its positive side on the test rows. */
struct BinaryMetrics
{
  double train_error = 0.0;
  double test_error = 0.0;
  double precision = 0.0;  ///< 0 when nothing was classified positive
  double recall = 0.0;     ///< 0 when the test set has no positive
  double f1 = 0.0;
};

/** Counts of (true label, predicted label). The predicted labels are the true labels plus any
 * other label met (e.g. "unknown"), in order of first appearance after the given ones. */
class ConfusionMatrix
{
public:
  explicit ConfusionMatrix(std::vector<std::string> labels = {});

  void
  add(const std::string& truth, const std::string& predicted);

  /** Adds every count of other (labels merged). */
  void
  merge(const ConfusionMatrix& other);

  const std::vector<std::string>&
  labels() const
  {
    return labels_;
  }
  std::size_t
  count(const std::string& truth, const std::string& predicted) const;
  std::size_t
  total() const;
  /** Correct / total; a truth label listed in correct_alias counts as correct when predicted as its
   * alias (e.g. "other" predicted "unknown"). 0 for an empty matrix. */
  double
  accuracy(const std::vector<std::pair<std::string, std::string>>& correct_alias = {}) const;

  /** Markdown table, rows = truth, columns = predicted. */
  std::string
  toMarkdown() const;

private:
  std::size_t
  indexOf(const std::string& label);

  std::vector<std::string> labels_;
  std::vector<std::vector<std::size_t>> counts_;
};

/** Accumulates the binary figures of one class's SVM from margins. */
class BinaryMetricsAccumulator
{
public:
  void
  addTrain(bool positive_truth, double margin);
  void
  addTest(bool positive_truth, double margin);
  void
  merge(const BinaryMetricsAccumulator& other);
  BinaryMetrics
  metrics() const;

private:
  std::size_t train_total_ = 0, train_wrong_ = 0;
  std::size_t test_total_ = 0, test_wrong_ = 0;
  std::size_t true_positive_ = 0, false_positive_ = 0, false_negative_ = 0;
};

}  // namespace pcl_grasp
