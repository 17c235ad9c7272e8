#pragma once

#include <pcl_grasp/grasping/grasp.h>
#include <pcl_grasp/pipeline/pipeline_result.h>
#include <pcl_grasp/segmentation/table_frame.h>
#include <pcl_grasp/segmentation/table_plane.h>
#include <pcl_grasp/segmentation/tabletop_object.h>

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace pcl_grasp
{
/** One object of a frame, as ScenePipeline found it. */
struct SceneObjectResult
{
  /** Its number in the frame, from 0, largest object first (the obstacles' owner id). */
  int id = 0;
  /** Its points (indices into the frame), centroid and box, in the frame's (camera) frame. */
  TabletopObject segment;
  /** The table frame the object pipeline saw it in (+Z the table normal, +X from the camera),
   * and the camera's position there. */
  TableFrame frame;
  /** The object pipeline's result, in the table frame: class, margins, timings, warnings. */
  PipelineResult result;
  /** False when the object pipeline could not run on it (error says why; then result is
   * empty). */
  bool classified = false;
  std::string error;
  /** The grasp in the frame's (camera) frame; meaningful only when has_grasp. A grasp that meets
   * the table or another object has feasible = false (result.warnings say what it meets). */
  Grasp grasp;
  bool has_grasp = false;
};

/** What ScenePipeline::run found in one frame. */
struct SceneResult
{
  /** The table (found false: no table, and no objects; warnings say why). */
  TablePlane table;
  std::vector<SceneObjectResult> objects;
  /** Frame-level problems that did not stop the run: no table, no object, objects left out. */
  std::vector<std::string> warnings;
  /** Milliseconds: "table", "objects" (the extraction), "obstacles", "classify" (every object's
   * pipeline run), "total". */
  std::vector<std::pair<std::string, double>> timings_ms;
  std::size_t input_points = 0;
  std::size_t finite_points = 0;
  bool organized = false;
  /** The camera position used, in the frame's frame (its sensor_origin_). */
  Eigen::Vector3f sensor_origin = Eigen::Vector3f::Zero();

  double
  timing(const std::string& stage) const
  {
    for (const auto& entry : timings_ms)
      if (entry.first == stage)
        return entry.second;
    return -1.0;
  }
};

}  // namespace pcl_grasp
