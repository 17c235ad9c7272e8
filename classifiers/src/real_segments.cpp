#include <pcl_grasp/classifiers/real_segments.h>
#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/io/object_loader.h>
#include <pcl_grasp/io/tsv_table.h>

#include <algorithm>
#include <filesystem>
#include <limits>

namespace pcl_grasp
{
std::vector<RealSegmentEntry>
readRealSegmentManifest(const std::string& manifest_path)
{
  const io::TsvTable table(manifest_path);
  table.requireColumns({"file", "label"});

  const auto folder = std::filesystem::absolute(manifest_path).parent_path();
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
