#pragma once

#include <pcl_grasp/io/geometry.h>

#include <Eigen/Core>

#include <optional>
#include <string>

namespace pcl_grasp_apps
{
/** What pcl_grasp_viewer --scene needs from its command line. */
struct SceneViewOptions
{
  std::string file;
  std::string output;
  std::string config_path;  ///< empty: the shipped configuration
  std::string model;        ///< overrides the configuration's model: (empty: keep)
  std::optional<Eigen::Vector3f> up;             ///< the table's expected up in the frame
  std::optional<Eigen::Vector3f> sensor_origin;  ///< overrides the frame's VIEWPOINT
  std::optional<int> panel_width, panel_height;
  bool show_timings = true;
  pcl_grasp::io::ReadLimits limits;
};

/** pcl_grasp_viewer --scene: the frame through a ScenePipeline, drawn by SceneFigure. Returns the
 * exit status. */
int
drawSceneFigure(const SceneViewOptions& options, const std::string& app);

}  // namespace pcl_grasp_apps
