#include <pcl_grasp/classifiers/feature_scaling.h>
#include <pcl_grasp/core/errors.h>

#include "text_format.h"

#include <algorithm>
#include <cmath>

namespace pcl_grasp
{
namespace
{
constexpr const char* kHeader = "pcl_grasp_feature_scaling";
constexpr const char* kMethod = "min_max";
constexpr std::size_t kMaxFileBytes = 128u << 20;
}  // namespace

void
FeatureScaling::fit(const std::vector<std::vector<float>>& rows)
{
  const std::string name = getClassName();
  if (rows.empty())
    throw InputError(name + "::fit: no rows");
  const std::size_t columns = rows.front().size();
  if (columns == 0)
    throw InputError(name + "::fit: row 0 is empty");
  std::vector<double> minimum(columns, 0.0);
  std::vector<double> maximum(columns, 0.0);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].size() != columns)
      throw InputError(name + "::fit: row " + std::to_string(i) + " has " +
                       std::to_string(rows[i].size()) + " values, row 0 has " +
                       std::to_string(columns));
    for (std::size_t j = 0; j < columns; ++j) {
      const double value = rows[i][j];
      if (!std::isfinite(value))
        throw InputError(name + "::fit: row " + std::to_string(i) + " column " +
                         std::to_string(j) + " is not finite");
      if (i == 0 || value < minimum[j])
        minimum[j] = value;
      if (i == 0 || value > maximum[j])
        maximum[j] = value;
    }
  }
  minimum_ = std::move(minimum);
  maximum_ = std::move(maximum);
}

std::vector<double>
FeatureScaling::apply(const std::vector<float>& row) const
{
  const std::string name = getClassName();
  if (empty())
    throw ModelError(name + "::apply: not fitted or loaded");
  if (row.size() != size())
    throw InputError(name + "::apply: row has " + std::to_string(row.size()) +
                     " values, the scaling was learned on " + std::to_string(size()));
  std::vector<double> scaled(row.size(), 0.0);
  for (std::size_t j = 0; j < row.size(); ++j) {
    const double value = row[j];
    if (!std::isfinite(value))
      throw InputError(name + "::apply: value " + std::to_string(j) + " is not finite");
    const double range = maximum_[j] - minimum_[j];
    if (range > 0.0)
      scaled[j] = -1.0 + 2.0 * (value - minimum_[j]) / range;
  }
  return scaled;
}

std::string
FeatureScaling::toString() const
{
  std::string text = std::string(kHeader) + " 1 " + kMethod + "\n";
  text += "size " + std::to_string(size()) + "\n";
  for (std::size_t j = 0; j < size(); ++j)
    text += std::to_string(j) + " " + detail::formatDouble(minimum_[j]) + " " +
            detail::formatDouble(maximum_[j]) + "\n";
  return text;
}

FeatureScaling
FeatureScaling::fromString(const std::string& text, const std::string& source)
{
  const std::string where = "scaling file " + source;
  const auto lines = detail::splitLines(text);
  std::size_t line_index = 0;
  // Blank lines are tolerated anywhere; everything else must be exactly as toString writes it.
  auto next = [&](std::vector<std::string>& tokens) {
    while (line_index < lines.size()) {
      tokens = detail::splitWhitespace(lines[line_index++]);
      if (!tokens.empty())
        return true;
    }
    return false;
  };
  std::vector<std::string> tokens;
  if (!next(tokens) || tokens.size() != 3 || tokens[0] != kHeader || tokens[1] != "1" ||
      tokens[2] != kMethod)
    throw ModelError(where + ": the first line is not '" + kHeader + " 1 " + kMethod + "'");
  long long declared = 0;
  if (!next(tokens) || tokens.size() != 2 || tokens[0] != "size" ||
      !detail::parseLongLong(tokens[1], declared) || declared < 1 ||
      declared > static_cast<long long>(kMaxColumns))
    throw ModelError(where + ": line " + std::to_string(line_index) +
                     " is not 'size N' with N in [1, " + std::to_string(kMaxColumns) + "]");
  FeatureScaling scaling;
  for (long long j = 0; j < declared; ++j) {
    if (!next(tokens))
      throw ModelError(where + ": truncated: " + std::to_string(j) + " of " +
                       std::to_string(declared) + " columns");
    double minimum = 0.0;
    double maximum = 0.0;
    if (tokens.size() != 3 || tokens[0] != std::to_string(j) ||
        !detail::parseDouble(tokens[1], minimum) || !detail::parseDouble(tokens[2], maximum) ||
        !std::isfinite(minimum) || !std::isfinite(maximum) || minimum > maximum)
      throw ModelError(where + ": line " + std::to_string(line_index) + " is not '" +
                       std::to_string(j) + " min max' with finite min <= max");
    scaling.minimum_.push_back(minimum);
    scaling.maximum_.push_back(maximum);
  }
  if (next(tokens))
    throw ModelError(where + ": unexpected content after the " + std::to_string(declared) +
                     " columns, line " + std::to_string(line_index));
  return scaling;
}

void
FeatureScaling::save(const std::string& path) const
{
  if (empty())
    throw ModelError(std::string(getClassName()) + "::save: not fitted or loaded");
  detail::writeModelFile(path, "scaling file", toString());
}

void
FeatureScaling::load(const std::string& path)
{
  *this = fromString(detail::readModelFile(path, "scaling file", kMaxFileBytes), path);
}

}  // namespace pcl_grasp
