#pragma once

#include <pcl_grasp/grasping/grasp.h>
#include <pcl_grasp/pipeline/pipeline_result.h>

#include <Eigen/Core>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace pcl_grasp
{
/** One line of pcl_grasp_classify's JSON output (resultJson), read back: what the viewer shows
 * instead of its own run (pcl_grasp_viewer --result), the grasps pcl_grasp_eval_grasps checks with
 * --classified-results. */
struct ClassifyRecord
{
  std::string file;
  /** The manifest's label, if the line has one. */
  std::string expected;
  std::string label;
  bool rejected = false;
  /** The margins' class names and values, in the line's order. */
  std::vector<std::string> classes;
  std::vector<double> margins;
  bool has_grasp = false;
  /** In the classified file's frame (metres); frame from approach and closing. */
  Grasp grasp;
  /** The camera position the grasp was planned with ("sensor_origin"; absent or null: none). */
  std::optional<Eigen::Vector3f> sensor_origin;
  std::vector<std::pair<std::string, double>> timings_ms;
  std::vector<std::string> warnings;

  /** Parses one line. Throws InputError "<source>: ..." for malformed JSON, an error line
   * ({"file":..,"error":..}, with its message) or a missing or ill-typed "class", "margins" or
   * "grasp" member. */
  static ClassifyRecord
  parse(const std::string& json_line, const std::string& source = "<result>");

  /** Overwrites the result's label, classes, margins, rejected flag, grasp (in the input frame,
   * as PipelineResult holds it), timings and warnings with this record's. */
  void
  applyTo(PipelineResult& result) const;
};

/** Every line of a pcl_grasp_classify output file by its "file", in order: the record, or the
 * message of an error line ({"file":..,"error":..}) in error. Throws InputError "<path>: ..." for
 * a missing file, a malformed line or a line without "file". */
struct ClassifyLine
{
  std::string file;
  std::string error;  ///< empty for a result line
  ClassifyRecord record;
};
std::vector<ClassifyLine>
readClassifyLines(const std::string& path);

/** The record for file among the lines of a pcl_grasp_classify output file: the line whose
 * "file" equals file, or ends with "/" + its base name (file is matched the same way); a file
 * with a single line is taken whatever its name. Throws InputError "<path>: ..." for a missing
 * file, malformed lines, or no (or more than one) matching line. */
ClassifyRecord
findClassifyRecord(const std::string& path, const std::string& file);

}  // namespace pcl_grasp
