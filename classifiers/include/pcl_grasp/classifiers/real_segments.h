#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace pcl_grasp
{
/** One row of a real-data manifest: the Kinect segments (shared/datasets/real_segments/) or the
 * PrimeSense turntable views (shared/datasets/real_views/). Both put a single view of one object
 * in a table frame; the columns they do not share are left at their defaults. */
struct RealSegmentEntry
{
  std::string path;           ///< absolute: the manifest's folder joined with the row's file
  std::string file;           ///< as written in the manifest
  std::string set;            ///< the manifest's folder name, e.g. "real_views"
  /** The physical object, "<set>/<name>": no two rows of different objects share it, so a split
   * by instance never puts one object on both sides. See readRealSegmentManifest. */
  std::string instance_key;
  std::string category;       ///< real_views: the source's class name, e.g. "coffee_mug"
  int instance = -1;          ///< real_views: the source's instance number; -1 if none
  std::string view;           ///< real_views: "<camera>_<frame>"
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

/** Reads a tab-separated real-data manifest whose first line names the columns. Columns may
 * come in any order; file and label are required. Throws InputError naming the file, line and
 * column of any problem (missing file or column, a wrong number of fields, a malformed number,
 * flag or vector, an instance column without a category column).
 *
 * The instance key: with an instance column (real_views), "<set>/<category>_<instance>". Without
 * one (real_segments), the physical object named at the start of each row's note
 * (physicalObjectFromNote), names that are a word prefix of one another merged ("white bowl" and
 * "white bowl, upside-down" are one bowl); if any row's note names none, the whole manifest is one
 * instance "<set>" (always safe: the real sets share no physical object). */
std::vector<RealSegmentEntry>
readRealSegmentManifest(const std::string& manifest_path);

/** The object a real_segments note starts with, lower case: the text before the first ',', ';',
 * '(' or " with ", and before a pose word (lying, standing, upright, upside-down, stacked).
 * "yellow plastic bowl/pot with two tab handles, upside-down" -> "yellow plastic bowl/pot".
 * Empty if nothing is left. */
std::string
physicalObjectFromNote(const std::string& note);

/** Loads a segment's PCD (x y z, metres, table frame); sensor_origin_ is its VIEWPOINT's, or
 * camera_in_table_frame for a file without one. Throws InputError "<path>: ..." if the file cannot
 * be read, its point count differs from a non-zero n_points or its VIEWPOINT's position from a
 * non-zero camera_in_table_frame by more than 1 mm (a file and manifest out of step). */
pcl::PointCloud<pcl::PointXYZ>::Ptr
loadRealSegment(const RealSegmentEntry& entry);

}  // namespace pcl_grasp
