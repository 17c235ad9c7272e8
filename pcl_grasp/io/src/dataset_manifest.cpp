#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/io/dataset_manifest.h>
#include <pcl_grasp/io/tsv_table.h>

#include <Eigen/LU>

#include <filesystem>

namespace pcl_grasp
{
namespace
{
Eigen::Matrix3f
rotation(const io::TsvTable& table, std::size_t row, const char* column)
{
  const std::vector<double> values = table.numbers(row, column, ',', 9);
  Eigen::Matrix3f r;
  for (int i = 0; i < 9; ++i)
    r(i / 3, i % 3) = static_cast<float>(values[i]);
  if (!(r * r.transpose()).isApprox(Eigen::Matrix3f::Identity(), 1e-3f) || r.determinant() < 0.f)
    table.fail(row, column, "not a rotation matrix");
  return r;
}
}  // namespace

std::vector<ManifestEntry>
readManifest(const std::string& manifest_path)
{
  const io::TsvTable table(manifest_path);
  table.requireColumns({"path", "label", "R", "scale_to_m"});

  const auto folder = std::filesystem::absolute(manifest_path).parent_path();
  std::vector<ManifestEntry> entries;
  for (std::size_t row = 0; row < table.rows(); ++row) {
    auto get = [&](const char* name) { return table.field(row, name); };
    ManifestEntry e;
    e.relative_path = get("path");
    if (e.relative_path.empty())
      table.fail(row, "path", "empty");
    e.path = (folder / e.relative_path).lexically_normal().string();
    e.label = get("label");
    if (e.label.empty())
      table.fail(row, "label", "empty");
    e.ambiguous = table.flag(row, "ambiguous");
    e.quality = table.hasColumn("quality") ? get("quality") : "ok";
    e.up = get("up");
    e.rotation = rotation(table, row, "R");
    e.scale_to_m = table.number(row, "scale_to_m");
    if (!(e.scale_to_m > 0.0))
      table.fail(row, "scale_to_m", "must be positive");
    e.metric = table.flag(row, "metric");
    if (table.has(row, "height_m"))
      e.height_m = table.number(row, "height_m");
    if (table.has(row, "width_m"))
      e.width_m = table.number(row, "width_m");
    e.dup_group = get("dup_group");
    e.source = get("source");
    e.license = get("license");
    e.note = get("note");
    entries.push_back(std::move(e));
  }
  return entries;
}

}  // namespace pcl_grasp
