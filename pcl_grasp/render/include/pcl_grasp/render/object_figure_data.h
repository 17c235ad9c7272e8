#pragma once

#include <pcl_grasp/grasping/grasp.h>
#include <pcl_grasp/grasping/gripper_model.h>
#include <pcl_grasp/pipeline/pipeline_result.h>
#include <pcl_grasp/render/figure_annotations.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/types.h>

#include <Eigen/Core>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace pcl_grasp
{
/** The fitted cylinder of CylinderHandleEstimation, for drawing: the axis from axis_point (at the
 * lowest point's height) height_m along axis_direction. */
struct CylinderOutline
{
  Eigen::Vector3f axis_point = Eigen::Vector3f::Zero();
  Eigen::Vector3f axis_direction = Eigen::Vector3f::UnitZ();
  float radius = 0.f;
  float height = 0.f;
};

/** Everything an ObjectFigure draws for one object, in the aligned frame (+Z up, base on z = 0;
 * see PipelineResult::aligned_cloud), so that every object is seen from the same canonical views.
 *
 * \code
 * const pcl_grasp::PipelineResult result = pipeline.run(cloud);
 * auto data = pcl_grasp::ObjectFigureData::fromResult(result, "mug.ply", config.grasp_plan.gripper);
 * pcl_grasp::ObjectFigure().render(data).savePng("mug.png");
 * \endcode */
struct ObjectFigureData
{
  /** Shown first in the caption (e.g. the file name). */
  std::string name;
  /** The points drawn, in the aligned frame. */
  pcl::PointCloud<pcl::PointXYZ>::ConstPtr cloud;
  /** Indices into cloud of the handle points (CylinderHandleEstimation::getHandleIndices). */
  pcl::Indices handle_indices;
  bool has_cylinder = false;
  CylinderOutline cylinder;
  /** PlateRimGrasp::getBucketMaxima, drawn as large markers. */
  std::vector<Eigen::Vector3f> bucket_maxima;

  /** As PipelineResult. */
  std::string label;
  std::vector<std::string> classes;
  std::vector<double> margins;
  bool rejected = false;
  bool has_grasp = false;
  /** In the aligned frame. */
  Grasp grasp;
  /** The camera position the grasp was planned with, in the aligned frame; drawn as an arrow
   * from the camera's side when set. */
  std::optional<Eigen::Vector3f> sensor_origin;
  GripperModel gripper;
  std::vector<std::pair<std::string, double>> timings_ms;
  std::vector<std::string> warnings;

  FigureAnnotations annotations;

  /** The result's values, its aligned cloud, and its grasp mapped to the aligned frame by
   * input_to_aligned; then computeRoles(). Throws InputError if the result has no aligned cloud. */
  static ObjectFigureData
  fromResult(const PipelineResult& result, const std::string& name,
             const GripperModel& gripper = GripperModel{});

  /** Fills handle_indices and the cylinder (CylinderHandleEstimation with default parameters, as
   * the mug_handle strategy runs it) and, for an object labelled "plate" or grasped by
   * "plate_rim", the bucket maxima (PlateRimGrasp with default parameters). A fit that fails on
   * this cloud (too few points, no top-view area) leaves its role empty and adds a warning. */
  void
  computeRoles();
};

}  // namespace pcl_grasp
