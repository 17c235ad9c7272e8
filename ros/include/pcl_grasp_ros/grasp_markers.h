#pragma once

#include <pcl_grasp/grasping/gripper_model.h>

#include <pcl_grasp_msgs/ObjectGraspArray.h>
#include <visualization_msgs/MarkerArray.h>

namespace pcl_grasp_ros
{
/** What RViz shows of an ObjectGraspArray, all in its header's frame and stamp:
 * - a DELETEALL first, so that the objects of the previous cloud disappear;
 * - namespace "boxes": each object's box (CUBE, the object's colour, translucent; id = object id);
 * - "labels": its class and best margin above the box (TEXT_VIEW_FACING), or "error";
 * - "gripper": for each grasp, the two fingers and the palm closed at the grasp's width
 *   (GripperShape::fromGrasp: CUBEs, ids 3 id .. 3 id + 2; blue when feasible, red when not);
 * - "approach": the approach arrow ending at the gripping point (ARROW by two points).
 * The colours are the project's figures' (SceneFigure::objectColour, palette::kGripper). */
struct GraspMarkerStyle
{
  float box_alpha = 0.35f;        ///< in [0, 1]
  float label_height_m = 0.025f;  ///< text height
  float arrow_shaft_m = 0.006f;   ///< arrow shaft diameter
};

visualization_msgs::MarkerArray
graspMarkers(const pcl_grasp_msgs::ObjectGraspArray& objects, const pcl_grasp::GripperModel& gripper,
             const GraspMarkerStyle& style = {});

/** The label text of an object: "<id> <class> <best margin>" ("2 mug +0.83"), or "<id> error". */
std::string
objectLabel(const pcl_grasp_msgs::ObjectGrasp& object);

}  // namespace pcl_grasp_ros
