#pragma once

#include <pcl_grasp/io/geometry.h>

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace pcl_grasp_apps
{
/** What pcl_grasp_classify --scene needs from its command line. */
struct SceneClassifyOptions
{
  std::vector<std::string> inputs;  ///< files, folders, globs (expandInputs)
  std::string config_path;          ///< empty: the shipped configuration
  std::string model;                ///< overrides the configuration's model: (empty: keep)
  std::string format = "json";      ///< json or table
  bool indices = false;             ///< each object's point indices in the JSON
  bool quiet = false;
  /** The table's expected up in the frame (overrides scene.table.up). */
  std::optional<Eigen::Vector3f> up;
  /** The camera position in the frame (overrides the file's VIEWPOINT; else (0, 0, 0), the
   * camera frame's origin). */
  std::optional<Eigen::Vector3f> sensor_origin;
  pcl_grasp::io::ReadLimits limits;
};

/** pcl_grasp_classify --scene: every frame through a ScenePipeline, one JSON line
 * (sceneResultJson) or a table per frame on stdout, a one-line error per failed file on stderr.
 * Returns the exit status (1 when a file failed). */
int
classifyScenes(const SceneClassifyOptions& options, const std::string& app);

}  // namespace pcl_grasp_apps
