#include <pcl_grasp/classifiers/real_segments.h>
#include <pcl_grasp/errors.h>
#include <pcl_grasp/io/object_loader.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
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

  long long
  count(const std::string& text, const std::string& column) const
  {
    char* end = nullptr;
    errno = 0;
    const long long value = std::strtoll(text.c_str(), &end, 10);
    if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || value < 0)
      fail(column, "'" + text + "' is not a non-negative integer");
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

  Eigen::Vector3f
  vector3(const std::string& text, const std::string& column) const
  {
    std::vector<double> values;
    std::stringstream ss(text);
    std::string item;
    while (ss >> item)
      values.push_back(number(item, column));
    if (values.size() != 3)
      fail(column, "expected 3 space-separated numbers, got " + std::to_string(values.size()));
    return Eigen::Vector3d(values[0], values[1], values[2]).cast<float>();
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

std::vector<RealSegmentEntry>
readRealSegmentManifest(const std::string& manifest_path)
{
  std::ifstream in(manifest_path);
  if (!in)
    throw InputError(manifest_path + ": cannot open manifest");
  std::string header_line;
  if (!std::getline(in, header_line))
    throw InputError(manifest_path + ": empty manifest");
  if (!header_line.empty() && header_line.back() == '\r')
    header_line.pop_back();
  std::map<std::string, std::size_t> column;
  const auto names = splitTabs(header_line);
  for (std::size_t i = 0; i < names.size(); ++i)
    column[names[i]] = i;
  for (const char* required : {"file", "label"})
    if (!column.count(required))
      throw InputError(manifest_path + ": the header has no '" + required + "' column");

  const auto folder = std::filesystem::absolute(manifest_path).parent_path();
  std::vector<RealSegmentEntry> entries;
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
    auto has = [&](const char* name) {
      return column.count(name) && !fields[column[name]].empty();
    };
    auto get = [&](const char* name) -> std::string {
      const auto it = column.find(name);
      return it == column.end() ? std::string() : fields[it->second];
    };
    RealSegmentEntry e;
    e.file = get("file");
    if (e.file.empty())
      parse.fail("file", "empty");
    e.path = (folder / e.file).lexically_normal().string();
    e.label = get("label");
    if (e.label.empty())
      parse.fail("label", "empty");
    e.scene = get("scene");
    e.split = get("split");
    if (has("object_id"))
      e.object_id = static_cast<int>(std::min<long long>(parse.count(get("object_id"), "object_id"),
                                                         std::numeric_limits<int>::max()));
    if (has("n_points"))
      e.n_points = static_cast<std::size_t>(parse.count(get("n_points"), "n_points"));
    e.ambiguous = parse.flag(get("ambiguous"), "ambiguous");
    e.occluded = parse.flag(get("occluded"), "occluded");
    if (has("height_m"))
      e.height_m = parse.number(get("height_m"), "height_m");
    if (has("width_m"))
      e.width_m = parse.number(get("width_m"), "width_m");
    if (has("up_normal_camera"))
      e.up_normal_camera = parse.vector3(get("up_normal_camera"), "up_normal_camera");
    if (has("camera_in_table_frame"))
      e.camera_in_table_frame =
          parse.vector3(get("camera_in_table_frame"), "camera_in_table_frame");
    e.note = get("note");
    entries.push_back(std::move(e));
  }
  return entries;
}

pcl::PointCloud<pcl::PointXYZ>::Ptr
loadRealSegment(const RealSegmentEntry& entry)
{
  auto cloud = io::loadObject<pcl::PointXYZ>(entry.path);
  if (entry.n_points > 0 && cloud->size() != entry.n_points)
    throw InputError(entry.path + ": has " + std::to_string(cloud->size()) +
                     " points, the manifest says " + std::to_string(entry.n_points));
  const Eigen::Vector3f& c = entry.camera_in_table_frame;
  cloud->sensor_origin_ = Eigen::Vector4f(c.x(), c.y(), c.z(), 0.f);
  return cloud;
}

}  // namespace pcl_grasp
