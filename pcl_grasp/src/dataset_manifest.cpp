#include <pcl_grasp/dataset_manifest.h>
#include <pcl_grasp/errors.h>

#include <Eigen/LU>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace pcl_grasp
{
namespace
{
std::vector<std::string>
splitTabs(const std::string& line)
{
  std::vector<std::string> fields;
  std::string::size_type start = 0;
  while (true) {
    const auto tab = line.find('\t', start);
    fields.push_back(line.substr(start, tab == std::string::npos ? std::string::npos : tab - start));
    if (tab == std::string::npos)
      return fields;
    start = tab + 1;
  }
}

class RowParser
{
public:
  RowParser(const std::string& file, std::size_t line) : where_(file + ":" + std::to_string(line)) {}

  double
  number(const std::string& text, const std::string& column) const
  {
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value))
      fail(column, "'" + text + "' is not a finite number");
    return value;
  }

  bool
  flag(const std::string& text, const std::string& column) const
  {
    if (text == "0" || text.empty())
      return false;
    if (text == "1")
      return true;
    fail(column, "'" + text + "' is not 0 or 1");
    return false;
  }

  Eigen::Matrix3f
  rotation(const std::string& text, const std::string& column) const
  {
    std::vector<double> values;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ','))
      values.push_back(number(item, column));
    if (values.size() != 9)
      fail(column, "expected 9 comma-separated numbers, got " + std::to_string(values.size()));
    Eigen::Matrix3f r;
    for (int i = 0; i < 9; ++i)
      r(i / 3, i % 3) = static_cast<float>(values[i]);
    if (!(r * r.transpose()).isApprox(Eigen::Matrix3f::Identity(), 1e-3f) || r.determinant() < 0.f)
      fail(column, "not a rotation matrix");
    return r;
  }

  [[noreturn]] void
  fail(const std::string& column, const std::string& problem) const
  {
    throw InputError(where_ + ": column " + column + ": " + problem);
  }

private:
  std::string where_;
};
}  // namespace

std::vector<ManifestEntry>
readManifest(const std::string& manifest_path)
{
  std::ifstream in(manifest_path);
  if (!in)
    throw InputError(manifest_path + ": cannot open manifest");
  std::string header_line;
  if (!std::getline(in, header_line))
    throw InputError(manifest_path + ": empty manifest");
  std::map<std::string, std::size_t> column;
  const auto names = splitTabs(header_line);
  for (std::size_t i = 0; i < names.size(); ++i)
    column[names[i]] = i;
  for (const char* required : {"path", "label", "R", "scale_to_m"})
    if (!column.count(required))
      throw InputError(manifest_path + ": the header has no '" + required + "' column");

  const auto folder = std::filesystem::absolute(manifest_path).parent_path();
  std::vector<ManifestEntry> entries;
  std::string line;
  std::size_t line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    if (line.empty())
      continue;
    const auto fields = splitTabs(line);
    const RowParser parse(manifest_path, line_number);
    if (fields.size() != names.size())
      parse.fail("*", "expected " + std::to_string(names.size()) + " tab-separated fields, got " +
                          std::to_string(fields.size()));
    auto get = [&](const char* name) -> std::string {
      const auto it = column.find(name);
      return it == column.end() ? std::string() : fields[it->second];
    };
    ManifestEntry e;
    e.relative_path = get("path");
    if (e.relative_path.empty())
      parse.fail("path", "empty");
    e.path = (folder / e.relative_path).lexically_normal().string();
    e.label = get("label");
    e.ambiguous = parse.flag(get("ambiguous"), "ambiguous");
    e.quality = column.count("quality") ? get("quality") : "ok";
    e.up = get("up");
    e.rotation = parse.rotation(get("R"), "R");
    e.scale_to_m = parse.number(get("scale_to_m"), "scale_to_m");
    if (!(e.scale_to_m > 0.0))
      parse.fail("scale_to_m", "must be positive");
    e.metric = parse.flag(get("metric"), "metric");
    if (column.count("height_m") && !get("height_m").empty())
      e.height_m = parse.number(get("height_m"), "height_m");
    if (column.count("width_m") && !get("width_m").empty())
      e.width_m = parse.number(get("width_m"), "width_m");
    e.dup_group = get("dup_group");
    e.source = get("source");
    e.license = get("license");
    e.note = get("note");
    entries.push_back(std::move(e));
  }
  return entries;
}

}  // namespace pcl_grasp
