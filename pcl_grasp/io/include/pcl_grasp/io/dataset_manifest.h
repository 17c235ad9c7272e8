#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace pcl_grasp
{
/** One row of a dataset manifest (see shared/datasets/README.md for the columns). */
struct ManifestEntry
{
  std::string path;           ///< absolute: the manifest's folder joined with the row's path
  std::string relative_path;  ///< as written in the manifest
  std::string label;          ///< bottle, plate, mug or other
  bool ambiguous = false;     ///< leave out of accuracy figures
  std::string quality;        ///< "ok" or "broken"
  std::string up;             ///< the file's up axis (+X ... -Z) or "R"
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();  ///< file -> +Z-up frame
  double scale_to_m = 1.0;    ///< file units -> metres
  bool metric = false;        ///< units known; only these are used for size checks
  double height_m = 0.0;      ///< extent along up after rotation and scale
  double width_m = 0.0;       ///< largest horizontal extent after rotation and scale
  std::string dup_group;      ///< near-duplicates share an id; empty = its own group
  std::string source;
  std::string license;
  std::string note;

  bool isBroken() const { return quality != "ok"; }
  /** The row counts for accuracy figures: not broken and not ambiguous. */
  bool isScorable() const { return !isBroken() && !ambiguous; }
};

/** Reads a tab-separated manifest whose first line names the columns. Columns may come in any order;
 * path, label, R and scale_to_m are required. Throws InputError naming the file, line and column of
 * any problem (missing file or column, a wrong number of fields, a malformed number or rotation). */
std::vector<ManifestEntry> readManifest(const std::string& manifest_path);

}  // namespace pcl_grasp
