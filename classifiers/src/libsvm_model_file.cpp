#include "libsvm_model_file.h"

#include <pcl_grasp/core/errors.h>

#include "text_format.h"

#include <cmath>
#include <set>
#include <vector>

namespace pcl_grasp
{
namespace detail
{
LibsvmModelHeader
validateLibsvmModel(const std::string& text, const std::string& path, std::size_t max_features)
{
  const std::string where = "model file " + path;
  const auto lines = splitLines(text);
  LibsvmModelHeader header;
  std::set<std::string> seen;
  bool has_gamma = false;
  bool has_coef0 = false;
  bool has_rho = false;
  bool has_label = false;
  bool has_nr_sv = false;
  bool has_prob_b = false;
  std::size_t line_index = 0;
  std::size_t line_number = 0;  // 1-based, of the line being checked
  auto fail = [&](const std::string& problem) {
    throw ModelError(where + ": line " + std::to_string(line_number) + ": " + problem);
  };
  auto finite = [&](const std::string& token, const std::string& field) {
    double value = 0.0;
    if (!parseDouble(token, value) || !std::isfinite(value))
      fail(field + " '" + token + "' is not a finite number");
    return value;
  };
  bool in_header = true;
  while (in_header) {
    if (line_index >= lines.size())
      throw ModelError(where + ": truncated or not a libsvm model (no 'SV' line ending the header)");
    line_number = line_index + 1;
    const auto tokens = splitWhitespace(lines[line_index++]);
    if (tokens.empty())
      fail("empty line in the header");
    const std::string& key = tokens[0];
    if (!seen.insert(key).second)
      fail("'" + key + "' given twice");
    auto expectCount = [&](std::size_t count) {
      if (tokens.size() != count + 1)
        fail("'" + key + "' needs " + std::to_string(count) + " value(s)");
    };
    if (key == "svm_type") {
      expectCount(1);
      if (tokens[1] != "c_svc")
        fail("svm_type '" + tokens[1] + "' is not c_svc");
    }
    else if (key == "kernel_type") {
      expectCount(1);
      if (tokens[1] != "linear" && tokens[1] != "polynomial" && tokens[1] != "rbf")
        fail("kernel_type '" + tokens[1] + "' is not linear, polynomial or rbf");
      header.kernel_type = tokens[1];
    }
    else if (key == "degree") {
      expectCount(1);
      if (!parseInt(tokens[1], header.degree) || header.degree < 1 || header.degree > 10)
        fail("degree '" + tokens[1] + "' is not in [1, 10]");
    }
    else if (key == "gamma") {
      expectCount(1);
      finite(tokens[1], key);
      has_gamma = true;
    }
    else if (key == "coef0") {
      expectCount(1);
      finite(tokens[1], key);
      has_coef0 = true;
    }
    else if (key == "nr_class") {
      expectCount(1);
      if (tokens[1] != "2")
        fail("nr_class '" + tokens[1] + "' is not 2 (a binary SVM)");
    }
    else if (key == "total_sv") {
      expectCount(1);
      long long total = 0;
      // Each support vector needs a line, so the line count bounds what libsvm will allocate.
      if (!parseLongLong(tokens[1], total) || total < 1 ||
          total > static_cast<long long>(lines.size()))
        fail("total_sv '" + tokens[1] + "' is not in [1, lines in the file]");
      header.total_sv = static_cast<int>(total);
    }
    else if (key == "rho") {
      expectCount(1);
      finite(tokens[1], key);
      has_rho = true;
    }
    else if (key == "label") {
      expectCount(2);
      if (!((tokens[1] == "1" && tokens[2] == "-1") || (tokens[1] == "-1" && tokens[2] == "1")))
        fail("label is not '1 -1' or '-1 1'");
      has_label = true;
    }
    else if (key == "probA") {
      expectCount(1);
      finite(tokens[1], key);
      header.probability = true;
    }
    else if (key == "probB") {
      expectCount(1);
      finite(tokens[1], key);
      has_prob_b = true;
    }
    else if (key == "nr_sv") {
      expectCount(2);
      if (header.total_sv == 0)
        fail("nr_sv before total_sv");
      long long a = 0;
      long long b = 0;
      if (!parseLongLong(tokens[1], a) || !parseLongLong(tokens[2], b) || a < 0 || b < 0 ||
          a + b != header.total_sv)
        fail("nr_sv is not two counts summing to total_sv");
      has_nr_sv = true;
    }
    else if (key == "SV") {
      expectCount(0);
      in_header = false;
    }
    else
      fail("unknown header field '" + key + "'");
  }
  for (const char* required : {"svm_type", "kernel_type", "nr_class", "total_sv"})
    if (!seen.count(required))
      throw ModelError(where + ": the header has no '" + required + "'");
  if (!has_rho || !has_label || !has_nr_sv)
    throw ModelError(where + ": the header lacks rho, label or nr_sv");
  if (header.probability != has_prob_b)
    throw ModelError(where + ": probA and probB must come together");
  if (header.kernel_type == "polynomial" && (header.degree == 0 || !has_gamma || !has_coef0))
    throw ModelError(where + ": a polynomial kernel needs degree, gamma and coef0");
  if (header.kernel_type == "rbf" && !has_gamma)
    throw ModelError(where + ": an rbf kernel needs gamma");

  int support_vectors = 0;
  for (; line_index < lines.size(); ++line_index) {
    line_number = line_index + 1;
    const auto tokens = splitWhitespace(lines[line_index]);
    if (tokens.empty()) {
      if (support_vectors < header.total_sv)
        fail("empty support vector line");
      continue;
    }
    if (support_vectors == header.total_sv) {
      fail("more support vectors than total_sv " + std::to_string(header.total_sv));
    }
    finite(tokens[0], "coefficient");
    int previous = 0;
    for (std::size_t t = 1; t < tokens.size(); ++t) {
      const auto colon = tokens[t].find(':');
      int index = 0;
      if (colon == std::string::npos || !parseInt(tokens[t].substr(0, colon), index))
        fail("'" + tokens[t] + "' is not index:value");
      if (index <= previous || index > static_cast<int>(max_features))
        fail("feature index " + std::to_string(index) + " is not increasing and in [1, " +
             std::to_string(max_features) + "]");
      double value = 0.0;
      if (!parseDouble(tokens[t].substr(colon + 1), value) || !std::isfinite(value))
        fail("'" + tokens[t] + "' has no finite value");
      previous = index;
    }
    if (previous > header.max_index)
      header.max_index = previous;
    ++support_vectors;
  }
  if (support_vectors != header.total_sv)
    throw ModelError(where + ": truncated: " + std::to_string(support_vectors) + " of " +
                     std::to_string(header.total_sv) + " support vectors");
  return header;
}

}  // namespace detail
}  // namespace pcl_grasp
