#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace pcl_grasp
{
/** One row of the real-segment manifest (shared/datasets/real_segments/README.md). */
struct RealSegmentEntry
{
  std::string path;           ///< absolute: the manifest's folder joined with the row's file
  std::string file;           ///< as written in the manifest
  std::string scene;          ///< the Kinect scene it was cut from
  std::string split;          ///< e.g. "learn"
  int object_id = 0;          ///< object id within the scene
  std::size_t n_points = 0;   ///< points in the PCD
  std::string label;          ///< bottle, plate, mug, mug_hidden_handle or other
  bool ambiguous = false;     ///< leave out of accuracy figures
  bool occluded = false;      ///< partly hidden by a neighbour
  double height_m = 0.0;      ///< visible extent along +Z
  double width_m = 0.0;       ///< visible horizontal extent
  Eigen::Vector3f up_normal_camera = Eigen::Vector3f::UnitZ();  ///< table normal, camera frame
  Eigen::Vector3f camera_in_table_frame = Eigen::Vector3f::Zero();  ///< metres
  std::string note;

  /** A mug whose handle this camera cannot see; report apart. */
  bool hasHiddenHandle() const { return label == "mug_hidden_handle"; }
  /** Counts for accuracy figures: not ambiguous. */
  bool isScorable() const { return !ambiguous; }
  /** The class a classifier should answer: "mug" for a mug with a hidden handle. */
  std::string classLabel() const { return hasHiddenHandle() ? std::string("mug") : label; }
};

/** Reads the tab-separated real-segment manifest whose first line names the columns. Columns may
 * come in any order; file and label are required. Throws InputError naming the file, line and
 * column of any problem (missing file or column, a wrong number of fields, a malformed number,
 * flag or vector). */
std::vector<RealSegmentEntry>
readRealSegmentManifest(const std::string& manifest_path);

/** Loads a segment's PCD (x y z, metres, table frame); sensor_origin_ is its VIEWPOINT's, or
 * camera_in_table_frame for a file without one. Throws InputError "<path>: ..." if the file cannot
 * be read, its point count differs from a non-zero n_points or its VIEWPOINT's position from a
 * non-zero camera_in_table_frame by more than 1 mm (a file and manifest out of step). */
pcl::PointCloud<pcl::PointXYZ>::Ptr
loadRealSegment(const RealSegmentEntry& entry);

}  // namespace pcl_grasp
