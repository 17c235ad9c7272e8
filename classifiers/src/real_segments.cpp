#include <pcl_grasp/classifiers/real_segments.h>
#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/io/object_loader.h>
#include <pcl_grasp/io/tsv_table.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <limits>
#include <map>

namespace pcl_grasp
{
namespace
{
/** "a b" is a word prefix of "a b c" (and of itself). */
bool
isWordPrefix(const std::string& prefix, const std::string& name)
{
  return name.compare(0, prefix.size(), prefix) == 0 &&
         (name.size() == prefix.size() || name[prefix.size()] == ' ');
}

/** Instance keys of rows without an instance column: one per physical object named by the notes,
 * or the whole set if a note names none. */
void
assignObjectKeys(std::vector<RealSegmentEntry>& entries, const std::string& set)
{
  std::vector<std::string> names;
  for (const auto& e : entries) {
    names.push_back(physicalObjectFromNote(e.note));
    if (names.back().empty()) {
      for (auto& each : entries)
        each.instance_key = set;
      return;
    }
  }
  // Each name maps to the shortest name that is a word prefix of it (chains shorten to the root).
  std::map<std::string, std::string> root;
  std::vector<std::string> sorted = names;
  std::sort(sorted.begin(), sorted.end(),
            [](const std::string& a, const std::string& b) { return a.size() < b.size(); });
  for (const auto& name : sorted) {
    std::string r = name;
    for (const auto& [known, known_root] : root)
      if (isWordPrefix(known, name) && known_root.size() < r.size())
        r = known_root;
    root.emplace(name, r);
  }
  for (std::size_t i = 0; i < entries.size(); ++i)
    entries[i].instance_key = set + "/" + root.at(names[i]);
}
}  // namespace

std::string
physicalObjectFromNote(const std::string& note)
{
  std::string name = note.substr(0, note.find_first_of(",;("));
  for (const char* stop : {" with ", " lying", " standing", " upright", " upside-down",
                           " stacked"}) {
    const auto at = (" " + name + " ").find(stop);
    if (at != std::string::npos)
      name = name.substr(0, at > 0 ? at - 1 : 0);
  }
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const auto first = name.find_first_not_of(" \t");
  if (first == std::string::npos)
    return {};
  return name.substr(first, name.find_last_not_of(" \t") - first + 1);
}

std::vector<RealSegmentEntry>
readRealSegmentManifest(const std::string& manifest_path)
{
  const io::TsvTable table(manifest_path);
  table.requireColumns({"file", "label"});

  const bool has_instance = table.hasColumn("instance");
  if (has_instance)
    table.requireColumns({"category"});
  const auto folder = std::filesystem::absolute(manifest_path).parent_path();
  const std::string set = folder.filename().string();
  std::vector<RealSegmentEntry> entries;
  for (std::size_t row = 0; row < table.rows(); ++row) {
    auto get = [&](const char* name) { return table.field(row, name); };
    auto has = [&](const char* name) { return table.has(row, name); };
    auto vector3 = [&](const char* name) -> Eigen::Vector3f {
      const std::vector<double> v = table.numbers(row, name, ' ', 3);
      return Eigen::Vector3d(v[0], v[1], v[2]).cast<float>();
    };
    RealSegmentEntry e;
    e.file = get("file");
    if (e.file.empty())
      table.fail(row, "file", "empty");
    e.path = (folder / e.file).lexically_normal().string();
    e.label = get("label");
    if (e.label.empty())
      table.fail(row, "label", "empty");
    e.scene = get("scene");
    e.split = get("split");
    if (has("object_id"))
      e.object_id = static_cast<int>(
          std::min<long long>(table.count(row, "object_id"), std::numeric_limits<int>::max()));
    if (has("n_points"))
      e.n_points = static_cast<std::size_t>(table.count(row, "n_points"));
    e.ambiguous = table.flag(row, "ambiguous");
    e.occluded = table.flag(row, "occluded");
    if (has("height_m"))
      e.height_m = table.number(row, "height_m");
    if (has("width_m"))
      e.width_m = table.number(row, "width_m");
    if (has("up_normal_camera"))
      e.up_normal_camera = vector3("up_normal_camera");
    if (has("camera_in_table_frame"))
      e.camera_in_table_frame = vector3("camera_in_table_frame");
    e.note = get("note");
    e.set = set;
    e.view = get("view");
    e.category = get("category");
    if (has_instance) {
      if (e.category.empty())
        table.fail(row, "category", "empty");
      e.instance = static_cast<int>(
          std::min<long long>(table.count(row, "instance"), std::numeric_limits<int>::max()));
      e.instance_key = set + "/" + e.category + "_" + std::to_string(e.instance);
    }
    entries.push_back(std::move(e));
  }
  if (!has_instance)
    assignObjectKeys(entries, set);
  return entries;
}

pcl::PointCloud<pcl::PointXYZ>::Ptr
loadRealSegment(const RealSegmentEntry& entry)
{
  auto cloud = io::loadObject<pcl::PointXYZ>(entry.path);
  if (entry.n_points > 0 && cloud->size() != entry.n_points)
    throw InputError(entry.path + ": has " + std::to_string(cloud->size()) +
                     " points, the manifest says " + std::to_string(entry.n_points));
  // The file's VIEWPOINT is the camera pose; the manifest's column repeats its position to 0.1 mm.
  const Eigen::Vector3f in_file = cloud->sensor_origin_.head<3>();
  const Eigen::Vector3f& in_manifest = entry.camera_in_table_frame;
  if (in_file.isZero(0.f))
    cloud->sensor_origin_ = Eigen::Vector4f(in_manifest.x(), in_manifest.y(), in_manifest.z(), 0.f);
  else if (!in_manifest.isZero(0.f) && (in_file - in_manifest).norm() > 1e-3f)
    throw InputError(entry.path + ": its VIEWPOINT puts the camera at (" +
                     std::to_string(in_file.x()) + ", " + std::to_string(in_file.y()) + ", " +
                     std::to_string(in_file.z()) + "), the manifest's camera_in_table_frame at (" +
                     std::to_string(in_manifest.x()) + ", " + std::to_string(in_manifest.y()) +
                     ", " + std::to_string(in_manifest.z()) + ")");
  return cloud;
}

}  // namespace pcl_grasp
