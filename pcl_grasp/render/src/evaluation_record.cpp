#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/render/evaluation_record.h>

#include <pcl_grasp/io/json_reader.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace pcl_grasp
{
namespace
{
namespace pt = boost::property_tree;

std::size_t
indexOf(std::vector<std::string>& labels, const std::string& label)
{
  const auto it = std::find(labels.begin(), labels.end(), label);
  if (it != labels.end())
    return static_cast<std::size_t>(it - labels.begin());
  labels.push_back(label);
  return labels.size() - 1;
}

EvaluationRecord
toRecord(const pt::ptree& tree, const std::string& where)
{
  EvaluationRecord record;
  for (const auto& [key, child] : tree)
    if (child.empty() && !key.empty())
      record.keys[key] = child.data();

  std::vector<std::string> classes;
  if (const auto per_class = tree.get_child_optional("per_class"))
    for (const auto& entry : *per_class)
      indexOf(classes, entry.first);
  std::vector<std::string> truth_labels = classes, predicted_labels = classes;
  std::vector<std::tuple<std::size_t, std::size_t, std::size_t>> cells;
  for (const auto& [key, value] : tree.get_child("confusion")) {
    const auto arrow = key.find("->");
    if (arrow == std::string::npos || arrow == 0 || arrow + 2 >= key.size())
      throw InputError(where + ": confusion key '" + key + "' is not \"truth->predicted\"");
    const std::string& text = value.data();
    std::size_t count = 0;
    std::size_t used = 0;
    try {
      count = std::stoul(text, &used);
    }
    catch (const std::exception&) {
      used = 0;
    }
    if (text.empty() || used != text.size() || text[0] == '-')
      throw InputError(where + ": confusion count of '" + key + "' ('" + text +
                       "') is not a whole number");
    const std::size_t truth = indexOf(truth_labels, key.substr(0, arrow));
    const std::size_t predicted = indexOf(predicted_labels, key.substr(arrow + 2));
    cells.emplace_back(truth, predicted, count);
  }
  if (truth_labels.empty() || predicted_labels.empty())
    throw InputError(where + ": the experiment has no labels (empty confusion and per_class)");
  record.confusion.truth_labels = truth_labels;
  record.confusion.predicted_labels = predicted_labels;
  record.confusion.counts.assign(truth_labels.size(),
                                 std::vector<std::size_t>(predicted_labels.size(), 0));
  for (const auto& [truth, predicted, count] : cells)
    record.confusion.counts[truth][predicted] += count;
  record.confusion.title = record.describe();
  const auto accuracy = record.keys.find("accuracy");
  if (accuracy != record.keys.end()) {
    try {
      record.confusion.accuracy = std::stod(accuracy->second);
    }
    catch (const std::exception&) {
      // "null" (not a number): computed from the diagonal.
    }
  }
  return record;
}
}  // namespace

std::string
EvaluationRecord::describe() const
{
  std::string out;
  for (const char* key : {"signature", "kernel", "split", "views"}) {
    const auto it = keys.find(key);
    if (it != keys.end())
      out += (out.empty() ? "" : " ") + it->second;
  }
  const auto objects = keys.find("objects");
  if (objects != keys.end())
    out += (out.empty() ? "" : ", ") + objects->second;
  return out.empty() ? "experiment" : out;
}

bool
EvaluationRecord::matches(const std::vector<std::pair<std::string, std::string>>& selection) const
{
  for (const auto& [key, value] : selection) {
    const auto it = keys.find(key);
    if (it == keys.end() || it->second != value)
      return false;
  }
  return true;
}

std::vector<EvaluationRecord>
readEvaluationRecords(const std::string& path)
{
  const std::string text = io::readJsonFile(path);
  io::checkJsonNesting(text, path);

  std::vector<EvaluationRecord> records;
  pt::ptree document;
  bool whole = false;
  try {
    std::istringstream stream(text);
    pt::read_json(stream, document);
    whole = true;
  }
  catch (const pt::json_parser_error&) {
  }
  if (whole) {
    if (const auto results = document.get_child_optional("results")) {
      std::size_t index = 0;
      for (const auto& [unused, experiment] : *results) {
        ++index;
        if (experiment.get_child_optional("confusion"))
          records.push_back(toRecord(experiment, path + ": results[" + std::to_string(index) + "]"));
      }
    }
    else if (document.get_child_optional("confusion"))
      records.push_back(toRecord(document, path));
  }
  else {
    std::istringstream lines(text);
    std::string line;
    std::size_t number = 0;
    while (std::getline(lines, line)) {
      ++number;
      if (line.find_first_not_of(" \t\r") == std::string::npos)
        continue;
      const pt::ptree tree = io::readJson(line, path + ":" + std::to_string(number));
      if (tree.get_child_optional("confusion"))
        records.push_back(toRecord(tree, path + ":" + std::to_string(number)));
    }
  }
  if (records.empty())
    throw InputError(path + ": no experiment with a \"confusion\" member (is it pcl_grasp_eval's "
                            "--json output?)");
  return records;
}

std::vector<std::pair<std::string, std::string>>
parseSelection(const std::string& text)
{
  std::vector<std::pair<std::string, std::string>> selection;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.empty())
      continue;
    const auto equals = item.find('=');
    if (equals == std::string::npos || equals == 0)
      throw ParameterError("--select: '" + item + "' is not key=value");
    selection.emplace_back(item.substr(0, equals), item.substr(equals + 1));
  }
  return selection;
}

}  // namespace pcl_grasp
