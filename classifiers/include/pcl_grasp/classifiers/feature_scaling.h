#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace pcl_grasp
{
/** Per-column linear scaling of feature rows to [-1, 1], learned on the training rows only (as
 * libsvm's svm-scale does with its default range).
 *
 * Column j maps min_j -> -1 and max_j -> +1, where min_j and max_j are the smallest and largest
 * training values. A constant column (min_j == max_j) maps to 0 for every input, so that it carries
 * no weight. Values outside the training range map outside [-1, 1]: they are not clipped, so an
 * object unlike the training set keeps its distance from the decision boundary (which the
 * classifier's rejection margin relies on).
 *
 * min/max rather than mean/std: the signature values are bounded fractions in [0, 1], and a bounded
 * range keeps the polynomial kernel's values well conditioned.
 *
 * The text file (save/load) holds full double precision in the "C" locale whatever the process
 * locale, so a loaded scaling gives bit-identical results. */
class FeatureScaling
{
public:
  using Ptr = std::shared_ptr<FeatureScaling>;
  using ConstPtr = std::shared_ptr<const FeatureScaling>;

  /** Learns min and max of each column. Throws InputError for no rows, an empty row, rows of
   * different sizes, or a non-finite value (naming the row and column). */
  void
  fit(const std::vector<std::vector<float>>& rows);

  /** The scaled row. Throws ModelError before fit/load, InputError for a row whose size is not
   * size() or that holds a non-finite value. */
  std::vector<double>
  apply(const std::vector<float>& row) const;

  /** Number of columns; 0 before fit/load. */
  std::size_t
  size() const
  {
    return minimum_.size();
  }

  bool
  empty() const
  {
    return minimum_.empty();
  }

  const std::vector<double>&
  minimum() const
  {
    return minimum_;
  }

  const std::vector<double>&
  maximum() const
  {
    return maximum_;
  }

  /** The text form: a header line "pcl_grasp_feature_scaling 1 min_max", a line "size N", then N
   * lines "index min max". */
  std::string
  toString() const;

  /** Parses toString's form; source names the origin (a file) in messages. Throws ModelError for
   * anything malformed, truncated, non-finite, or with min > max. */
  static FeatureScaling
  fromString(const std::string& text, const std::string& source = "scaling");

  /** Throws ModelError if empty or the file cannot be written. */
  void
  save(const std::string& path) const;

  /** Throws ModelError naming the file if it is missing, unreadable or malformed. */
  void
  load(const std::string& path);

  /** Largest column count a scaling file may declare. */
  static constexpr std::size_t kMaxColumns = 1'000'000;

  static const char*
  getClassName()
  {
    return "FeatureScaling";
  }

private:
  std::vector<double> minimum_;
  std::vector<double> maximum_;
};

}  // namespace pcl_grasp
