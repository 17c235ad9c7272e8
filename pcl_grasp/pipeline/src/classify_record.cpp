#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/pipeline/classify_record.h>

#include <pcl_grasp/io/json_reader.h>

#include <boost/property_tree/ptree.hpp>

#include <Eigen/Core>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

namespace pcl_grasp
{
namespace
{
namespace pt = boost::property_tree;

double
number(const pt::ptree& node, const std::string& what, const std::string& source)
{
  const std::string& text = node.data();
  if (text == "null")
    return std::numeric_limits<double>::quiet_NaN();
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  }
  catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size() || !node.empty())
    throw InputError(source + ": " + what + " ('" + text + "') is not a number");
  return value;
}

bool
boolean(const pt::ptree& node, const std::string& what, const std::string& source)
{
  if (node.data() == "true")
    return true;
  if (node.data() == "false")
    return false;
  throw InputError(source + ": " + what + " ('" + node.data() + "') is not true or false");
}

Eigen::Vector3f
vector3(const pt::ptree& node, const std::string& what, const std::string& source)
{
  std::vector<double> values;
  for (const auto& [key, child] : node)
    values.push_back(number(child, what, source));
  if (values.size() != 3 || !node.data().empty())
    throw InputError(source + ": " + what + " is not an array of three numbers");
  return Eigen::Vector3d(values[0], values[1], values[2]).cast<float>();
}

const pt::ptree&
child(const pt::ptree& tree, const std::string& key, const std::string& source)
{
  const auto found = tree.get_child_optional(key);
  if (!found)
    throw InputError(source + ": no \"" + key + "\" member (is it pcl_grasp_classify's output?)");
  return *found;
}

std::string
baseName(const std::string& path)
{
  return std::filesystem::path(path).filename().string();
}
}  // namespace

ClassifyRecord
ClassifyRecord::parse(const std::string& json_line, const std::string& source)
{
  const pt::ptree tree = io::readJson(json_line, source);
  ClassifyRecord record;
  record.file = tree.get<std::string>("file", "");
  if (const auto error = tree.get_optional<std::string>("error"))
    throw InputError(source + ": the line reports an error for " + record.file + ": " + *error);
  record.expected = tree.get<std::string>("expected", "");
  record.label = child(tree, "class", source).data();
  if (record.label.empty())
    throw InputError(source + ": \"class\" is empty");
  if (const auto rejected = tree.get_child_optional("rejected"))
    record.rejected = boolean(*rejected, "rejected", source);
  for (const auto& [name, value] : child(tree, "margins", source)) {
    record.classes.push_back(name);
    record.margins.push_back(number(value, "margin of " + name, source));
  }
  const pt::ptree& grasp = child(tree, "grasp", source);
  if (!(grasp.empty() && grasp.data() == "null")) {
    Grasp& g = record.grasp;
    g.position = vector3(child(grasp, "position", source), "grasp.position", source);
    const Eigen::Vector3f approach =
        vector3(child(grasp, "approach", source), "grasp.approach", source);
    const Eigen::Vector3f closing =
        vector3(child(grasp, "closing", source), "grasp.closing", source);
    try {
      g.frame = Grasp::makeFrame(approach, closing);
    }
    catch (const InputError& e) {
      throw InputError(source + ": grasp: " + e.what());
    }
    g.width = static_cast<float>(number(child(grasp, "width", source), "grasp.width", source));
    if (const auto score = grasp.get_child_optional("score"))
      g.score = static_cast<float>(number(*score, "grasp.score", source));
    g.strategy = grasp.get<std::string>("strategy", "");
    if (const auto feasible = grasp.get_child_optional("feasible"))
      g.feasible = boolean(*feasible, "grasp.feasible", source);
    g.object_class = record.label;
    if (!g.position.allFinite() || !std::isfinite(g.width))
      throw InputError(source + ": grasp position or width is not finite");
    record.has_grasp = true;
  }
  if (const auto origin = tree.get_child_optional("sensor_origin"))
    if (!(origin->empty() && origin->data() == "null")) {
      record.sensor_origin = vector3(*origin, "sensor_origin", source);
      if (!record.sensor_origin->allFinite())
        throw InputError(source + ": sensor_origin is not finite");
    }
  if (const auto timings = tree.get_child_optional("timings_ms"))
    for (const auto& [stage, value] : *timings)
      record.timings_ms.emplace_back(stage, number(value, "time of " + stage, source));
  if (const auto warnings = tree.get_child_optional("warnings"))
    for (const auto& entry : *warnings)
      record.warnings.push_back(entry.second.data());
  return record;
}

void
ClassifyRecord::applyTo(PipelineResult& result) const
{
  result.label = label;
  result.rejected = rejected;
  result.classes = classes;
  result.margins = margins;
  result.probabilities.clear();
  result.has_grasp = has_grasp;
  result.grasp = has_grasp ? grasp : Grasp{};
  result.sensor_origin = sensor_origin;
  result.timings_ms = timings_ms;
  result.warnings = warnings;
}

std::vector<ClassifyLine>
readClassifyLines(const std::string& path)
{
  std::istringstream in(io::readJsonFile(path));
  std::vector<ClassifyLine> lines;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos)
      continue;
    const std::string source = path + ":" + std::to_string(number);
    const pt::ptree tree = io::readJson(line, source);
    ClassifyLine entry;
    entry.file = tree.get<std::string>("file", "");
    if (entry.file.empty())
      throw InputError(source + ": no \"file\" member (is it pcl_grasp_classify's output?)");
    if (const auto error = tree.get_optional<std::string>("error"))
      entry.error = error->empty() ? std::string("error") : *error;
    else
      entry.record = ClassifyRecord::parse(line, source);
    lines.push_back(std::move(entry));
  }
  return lines;
}

ClassifyRecord
findClassifyRecord(const std::string& path, const std::string& file)
{
  std::istringstream in(io::readJsonFile(path));
  std::vector<std::pair<std::size_t, std::string>> lines;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") != std::string::npos)
      lines.emplace_back(number, line);
  }
  if (lines.empty())
    throw InputError(path + ": no JSON line in the file");
  if (lines.size() == 1)
    return ClassifyRecord::parse(lines.front().second,
                                 path + ":" + std::to_string(lines.front().first));

  const std::string base = baseName(file);
  std::vector<ClassifyRecord> exact, by_name;
  for (const auto& [n, text] : lines) {
    const pt::ptree tree = io::readJson(text, path + ":" + std::to_string(n));
    const std::string name = tree.get<std::string>("file", "");
    const bool same = name == file;
    const bool same_base = !base.empty() && baseName(name) == base;
    if (!same && !same_base)
      continue;
    ClassifyRecord record = ClassifyRecord::parse(text, path + ":" + std::to_string(n));
    (same ? exact : by_name).push_back(record);
  }
  if (exact.size() == 1)
    return exact.front();
  if (exact.empty() && by_name.size() == 1)
    return by_name.front();
  if (exact.empty() && by_name.empty())
    throw InputError(path + ": no line has \"file\" " + file);
  throw InputError(path + ": several lines match " + file);
}

}  // namespace pcl_grasp
