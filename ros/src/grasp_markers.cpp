#include <pcl_grasp_ros/grasp_markers.h>
#include <pcl_grasp_ros/object_grasp_messages.h>

#include <pcl_grasp/grasping/gripper_shape.h>
#include <pcl_grasp/render/colour.h>
#include <pcl_grasp/render/scene_figure.h>

#include <algorithm>
#include <cstdio>

namespace pcl_grasp_ros
{
namespace
{
std_msgs::ColorRGBA
colourMessage(const pcl_grasp::Colour& colour, float alpha)
{
  std_msgs::ColorRGBA out;
  out.r = colour.r / 255.f;
  out.g = colour.g / 255.f;
  out.b = colour.b / 255.f;
  out.a = alpha;
  return out;
}

visualization_msgs::Marker
marker(const pcl_grasp_msgs::ObjectGraspArray& objects, const char* ns, int id, int type)
{
  visualization_msgs::Marker out;
  out.header = objects.header;
  out.ns = ns;
  out.id = id;
  out.type = type;
  out.action = visualization_msgs::Marker::ADD;
  out.pose.orientation.w = 1.0;
  out.frame_locked = false;
  return out;
}

visualization_msgs::Marker
boxMarker(const pcl_grasp_msgs::ObjectGraspArray& objects, const char* ns, int id,
          const pcl_grasp::OrientedBox& box, const std_msgs::ColorRGBA& colour)
{
  visualization_msgs::Marker out = marker(objects, ns, id, visualization_msgs::Marker::CUBE);
  out.pose = poseMessage(box.centre, box.rotation);
  // RViz draws nothing for a zero scale: a flat box keeps a sliver of thickness.
  out.scale.x = std::max(2.0 * box.half_extents.x(), 1e-4);
  out.scale.y = std::max(2.0 * box.half_extents.y(), 1e-4);
  out.scale.z = std::max(2.0 * box.half_extents.z(), 1e-4);
  out.color = colour;
  return out;
}

/** The grasp as the library holds it, back from its pose and width. */
pcl_grasp::Grasp
graspOf(const pcl_grasp_msgs::ObjectGrasp& object)
{
  const Eigen::Isometry3d pose = poseTransform(object.grasp_pose);
  pcl_grasp::Grasp grasp;
  grasp.position = pose.translation().cast<float>();
  grasp.frame = pose.linear().cast<float>();
  grasp.width = object.width;
  grasp.feasible = object.feasible;
  return grasp;
}
}  // namespace

std::string
objectLabel(const pcl_grasp_msgs::ObjectGrasp& object)
{
  std::string out = std::to_string(object.id) + " ";
  if (!object.error.empty() || object.object_class.empty())
    return out + "error";
  out += object.object_class;
  if (!object.margins.empty()) {
    char margin[32];
    std::snprintf(margin, sizeof margin, " %+.2f",
                  *std::max_element(object.margins.begin(), object.margins.end()));
    out += margin;
  }
  return out;
}

visualization_msgs::MarkerArray
graspMarkers(const pcl_grasp_msgs::ObjectGraspArray& objects, const pcl_grasp::GripperModel& gripper,
             const GraspMarkerStyle& style)
{
  visualization_msgs::MarkerArray out;
  visualization_msgs::Marker clear = marker(objects, "", 0, visualization_msgs::Marker::CUBE);
  clear.action = visualization_msgs::Marker::DELETEALL;
  out.markers.push_back(clear);

  for (const auto& object : objects.objects) {
    const pcl_grasp::Colour colour = pcl_grasp::SceneFigure::objectColour(object.id);
    pcl_grasp::OrientedBox box;
    const Eigen::Isometry3d box_pose = poseTransform(object.box_pose);
    box.centre = box_pose.translation().cast<float>();
    box.rotation = box_pose.linear().cast<float>();
    box.half_extents = Eigen::Vector3f(object.box_size.x, object.box_size.y, object.box_size.z) / 2.f;
    out.markers.push_back(
        boxMarker(objects, "boxes", object.id, box, colourMessage(colour, style.box_alpha)));

    visualization_msgs::Marker label =
        marker(objects, "labels", object.id, visualization_msgs::Marker::TEXT_VIEW_FACING);
    // Above the box's highest corner along the box's third axis (the table's normal).
    const Eigen::Vector3f top = box.centre + box.rotation.col(2) * (box.half_extents.z() +
                                                                     style.label_height_m);
    label.pose.position = pointMessage(top.cast<double>());
    label.scale.z = style.label_height_m;
    label.color = colourMessage(colour, 1.f);
    label.text = objectLabel(object);
    out.markers.push_back(label);

    if (!object.has_grasp)
      continue;
    const pcl_grasp::Grasp grasp = graspOf(object);
    const pcl_grasp::GripperShape shape = pcl_grasp::GripperShape::fromGrasp(grasp, gripper);
    const std_msgs::ColorRGBA gripper_colour = colourMessage(
        object.feasible ? pcl_grasp::palette::kGripper : pcl_grasp::palette::kFailure, 0.9f);
    out.markers.push_back(boxMarker(objects, "gripper", 3 * object.id, shape.fingers[0], gripper_colour));
    out.markers.push_back(
        boxMarker(objects, "gripper", 3 * object.id + 1, shape.fingers[1], gripper_colour));
    out.markers.push_back(boxMarker(objects, "gripper", 3 * object.id + 2, shape.palm, gripper_colour));

    visualization_msgs::Marker arrow =
        marker(objects, "approach", object.id, visualization_msgs::Marker::ARROW);
    arrow.points = {pointMessage(shape.arrow_start.cast<double>()),
                    pointMessage(shape.arrow_end.cast<double>())};
    arrow.scale.x = style.arrow_shaft_m;
    arrow.scale.y = 2.f * style.arrow_shaft_m;
    arrow.scale.z = 3.f * style.arrow_shaft_m;
    arrow.color = colourMessage(pcl_grasp::palette::kApproach, 1.f);
    out.markers.push_back(arrow);
  }
  return out;
}

}  // namespace pcl_grasp_ros
