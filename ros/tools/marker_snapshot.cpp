#include "marker_snapshot.h"

#include <pcl_grasp_ros/object_grasp_messages.h>

#include <pcl_grasp/core/oriented_box.h>
#include <pcl_grasp/render/camera.h>
#include <pcl_grasp/render/scene_painter.h>

namespace pcl_grasp_ros
{
namespace
{
pcl_grasp::Colour
colourOf(const std_msgs::ColorRGBA& c)
{
  const auto channel = [](float v) {
    return static_cast<std::uint8_t>(std::clamp(v * 255.f + 0.5f, 0.f, 255.f));
  };
  return {channel(c.r), channel(c.g), channel(c.b)};
}

Eigen::Vector3f
vectorOf(const geometry_msgs::Point& p)
{
  return Eigen::Vector3f(p.x, p.y, p.z);
}
}  // namespace

pcl_grasp::Canvas
markerSnapshot(const visualization_msgs::MarkerArray& markers,
               const pcl::PointCloud<pcl::PointXYZRGB>& cloud, int width, int height,
               float vertical_fov_rad)
{
  pcl_grasp::Canvas canvas(width, height);
  // The optical frame's camera: at the origin, looking along +Z, the image's top towards -Y.
  const auto camera = pcl_grasp::Camera::perspective(Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitZ(),
                                                     -Eigen::Vector3f::UnitY(), width, height,
                                                     vertical_fov_rad);
  pcl_grasp::ScenePainter painter(canvas, camera);
  for (const auto& p : cloud)
    if (p.getVector3fMap().allFinite())
      painter.drawPoint(p.getVector3fMap(), pcl_grasp::Colour(p.r, p.g, p.b), 1.2f, false);

  for (const auto& marker : markers.markers) {
    if (marker.action != visualization_msgs::Marker::ADD)
      continue;
    const pcl_grasp::Colour colour = colourOf(marker.color);
    const Eigen::Isometry3d pose = poseTransform(marker.pose);
    switch (marker.type) {
    case visualization_msgs::Marker::CUBE: {
      pcl_grasp::OrientedBox box;
      box.centre = pose.translation().cast<float>();
      box.rotation = pose.linear().cast<float>();
      box.half_extents = Eigen::Vector3f(marker.scale.x, marker.scale.y, marker.scale.z) / 2.f;
      if (marker.color.a < 0.5f)
        painter.drawBoxEdges(box, colour, 2.f);
      else
        painter.drawBox(box, colour);
      break;
    }
    case visualization_msgs::Marker::ARROW:
      if (marker.points.size() == 2)
        painter.drawArrow(vectorOf(marker.points[0]), vectorOf(marker.points[1]), colour, 3.f);
      break;
    case visualization_msgs::Marker::TEXT_VIEW_FACING:
      // Dark under the colour, readable on any background (as SceneFigure's labels).
      painter.drawLabel(pose.translation().cast<float>(), marker.text, pcl_grasp::palette::kBlack,
                        0.5, Eigen::Vector2i(-29, -5));
      painter.drawLabel(pose.translation().cast<float>(), marker.text, colour, 0.5,
                        Eigen::Vector2i(-30, -6));
      break;
    default:
      break;
    }
  }
  return canvas;
}

}  // namespace pcl_grasp_ros
