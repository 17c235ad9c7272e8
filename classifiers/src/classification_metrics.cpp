#include <pcl_grasp/classifiers/classification_metrics.h>

#include <algorithm>
#include <sstream>

namespace pcl_grasp
{
ConfusionMatrix::ConfusionMatrix(std::vector<std::string> labels)
{
  for (const auto& label : labels)
    indexOf(label);
}

std::size_t
ConfusionMatrix::indexOf(const std::string& label)
{
  const auto found = std::find(labels_.begin(), labels_.end(), label);
  if (found != labels_.end())
    return static_cast<std::size_t>(found - labels_.begin());
  labels_.push_back(label);
  for (auto& row : counts_)
    row.push_back(0);
  counts_.emplace_back(labels_.size(), 0);
  return labels_.size() - 1;
}

void
ConfusionMatrix::add(const std::string& truth, const std::string& predicted)
{
  const std::size_t t = indexOf(truth);
  const std::size_t p = indexOf(predicted);
  ++counts_[t][p];
}

void
ConfusionMatrix::merge(const ConfusionMatrix& other)
{
  for (std::size_t t = 0; t < other.labels_.size(); ++t)
    for (std::size_t p = 0; p < other.labels_.size(); ++p) {
      const std::size_t n = other.counts_[t][p];
      if (n == 0)
        continue;
      const std::size_t mt = indexOf(other.labels_[t]);
      const std::size_t mp = indexOf(other.labels_[p]);
      counts_[mt][mp] += n;
    }
}

std::size_t
ConfusionMatrix::count(const std::string& truth, const std::string& predicted) const
{
  const auto t = std::find(labels_.begin(), labels_.end(), truth);
  const auto p = std::find(labels_.begin(), labels_.end(), predicted);
  if (t == labels_.end() || p == labels_.end())
    return 0;
  return counts_[t - labels_.begin()][p - labels_.begin()];
}

std::size_t
ConfusionMatrix::total() const
{
  std::size_t sum = 0;
  for (const auto& row : counts_)
    for (const auto n : row)
      sum += n;
  return sum;
}

double
ConfusionMatrix::accuracy(
    const std::vector<std::pair<std::string, std::string>>& correct_alias) const
{
  const std::size_t n = total();
  if (n == 0)
    return 0.0;
  std::size_t correct = 0;
  for (std::size_t t = 0; t < labels_.size(); ++t) {
    correct += counts_[t][t];
    for (const auto& [truth, alias] : correct_alias)
      if (truth == labels_[t])
        correct += count(truth, alias);
  }
  return static_cast<double>(correct) / static_cast<double>(n);
}

std::string
ConfusionMatrix::toMarkdown() const
{
  std::vector<bool> has_truth(labels_.size(), false), has_prediction(labels_.size(), false);
  for (std::size_t t = 0; t < labels_.size(); ++t)
    for (std::size_t p = 0; p < labels_.size(); ++p)
      if (counts_[t][p] > 0) {
        has_truth[t] = true;
        has_prediction[p] = true;
      }
  std::ostringstream out;
  out << "| true \\ predicted |";
  for (std::size_t p = 0; p < labels_.size(); ++p)
    if (has_prediction[p])
      out << ' ' << labels_[p] << " |";
  out << "\n|---|";
  for (std::size_t p = 0; p < labels_.size(); ++p)
    if (has_prediction[p])
      out << "---|";
  out << '\n';
  for (std::size_t t = 0; t < labels_.size(); ++t) {
    if (!has_truth[t])
      continue;
    out << "| " << labels_[t] << " |";
    for (std::size_t p = 0; p < labels_.size(); ++p)
      if (has_prediction[p])
        out << ' ' << counts_[t][p] << " |";
    out << '\n';
  }
  return out.str();
}

void
BinaryMetricsAccumulator::addTrain(bool positive_truth, double margin)
{
  ++train_total_;
  if ((margin > 0.0) != positive_truth)
    ++train_wrong_;
}

void
BinaryMetricsAccumulator::addTest(bool positive_truth, double margin)
{
  const bool positive = margin > 0.0;
  ++test_total_;
  if (positive != positive_truth)
    ++test_wrong_;
  if (positive && positive_truth)
    ++true_positive_;
  else if (positive)
    ++false_positive_;
  else if (positive_truth)
    ++false_negative_;
}

void
BinaryMetricsAccumulator::merge(const BinaryMetricsAccumulator& other)
{
  train_total_ += other.train_total_;
  train_wrong_ += other.train_wrong_;
  test_total_ += other.test_total_;
  test_wrong_ += other.test_wrong_;
  true_positive_ += other.true_positive_;
  false_positive_ += other.false_positive_;
  false_negative_ += other.false_negative_;
}

BinaryMetrics
BinaryMetricsAccumulator::metrics() const
{
  const auto ratio = [](std::size_t a, std::size_t b) {
    return b == 0 ? 0.0 : static_cast<double>(a) / static_cast<double>(b);
  };
  BinaryMetrics m;
  m.train_error = ratio(train_wrong_, train_total_);
  m.test_error = ratio(test_wrong_, test_total_);
  m.precision = ratio(true_positive_, true_positive_ + false_positive_);
  m.recall = ratio(true_positive_, true_positive_ + false_negative_);
  m.f1 = m.precision + m.recall > 0.0 ? 2.0 * m.precision * m.recall / (m.precision + m.recall)
                                      : 0.0;
  return m;
}

}  // namespace pcl_grasp
