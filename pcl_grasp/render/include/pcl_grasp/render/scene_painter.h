#pragma once

#include <pcl_grasp/render/camera.h>
#include <pcl_grasp/render/canvas.h>
#include <pcl_grasp/render/colour.h>
#include <pcl_grasp/core/oriented_box.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/types.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace pcl_grasp
{
/** Draws 3D primitives through a Camera onto a Canvas (the canvas and the camera should have the
 * same size): point splats, lines, arrows, circles, boxes and labels.
 *
 * Depth shading, when set, makes nearer things brighter: a colour is scaled by 1 at near_depth
 * down to far_brightness at far_depth (clamped outside). Segments crossing a perspective camera's
 * near plane are clipped there.
 *
 * \code
 * pcl_grasp::Canvas canvas(400, 300);
 * const auto camera = pcl_grasp::Camera::perspective(eye, target, Eigen::Vector3f::UnitZ(), 400,
 *                                                    300, 0.7f);
 * pcl_grasp::ScenePainter painter(canvas, camera);
 * painter.fitDepthShading(*cloud);
 * painter.drawPoints(*cloud, pcl_grasp::palette::kPoint, 2.f);
 * painter.drawArrow(from, to, pcl_grasp::palette::kApproach, 2.f);
 * \endcode */
class ScenePainter
{
public:
  /** The canvas must outlive the painter. */
  ScenePainter(Canvas& canvas, const Camera& camera);

  const Camera&
  getCamera() const
  {
    return camera_;
  }
  Canvas&
  getCanvas()
  {
    return canvas_;
  }

  /** Nearer is brighter: factor 1 at near_depth, far_brightness at far_depth (in [0, 1]). Throws
   * ParameterError unless near_depth < far_depth, both finite. */
  void
  setDepthShading(float near_depth, float far_depth, float far_brightness = 0.35f);
  /** The shading range from the depths of the cloud's finite points (off if there are none or
   * they share one depth). */
  void
  fitDepthShading(const pcl::PointCloud<pcl::PointXYZ>& cloud, float far_brightness = 0.35f);
  void
  disableDepthShading()
  {
    shading_ = false;
  }
  /** The colour as depth shading shows it at that depth (unchanged if shading is off). */
  Colour
  shade(const Colour& colour, float depth) const;

  /** A disc splat of radius_px at the point, depth-shaded if shaded. False if not visible. */
  bool
  drawPoint(const Eigen::Vector3f& point, const Colour& colour, float radius_px,
            bool shaded = true);
  /** Every finite point; indices (optional) select some. */
  void
  drawPoints(const pcl::PointCloud<pcl::PointXYZ>& cloud, const Colour& colour, float radius_px,
             const pcl::Indices* indices = nullptr);

  /** A marker drawn over everything (no depth): a disc of radius_px with a one-pixel outline
   * ring. False if not visible. */
  bool
  drawMarker(const Eigen::Vector3f& point, const Colour& colour, float radius_px,
             const Colour& outline = palette::kBlack);

  void
  drawLine(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Colour& colour,
           float thickness_px = 1.f, bool depth_test = false);
  void
  drawPolyline(const std::vector<Eigen::Vector3f>& points, bool closed, const Colour& colour,
               float thickness_px = 1.f, bool depth_test = false);
  /** A line from `from` to `to` with a two-stroke head at `to` of head_px pixels (in the image,
   * so that it reads at any distance). */
  void
  drawArrow(const Eigen::Vector3f& from, const Eigen::Vector3f& to, const Colour& colour,
            float thickness_px = 2.f, float head_px = 12.f, bool depth_test = false);
  /** A circle of radius about centre in the plane normal to normal, as a closed polyline of
   * segments pieces. */
  void
  drawCircle(const Eigen::Vector3f& centre, const Eigen::Vector3f& normal, float radius,
             const Colour& colour, float thickness_px = 1.f, bool depth_test = false,
             int segments = 72);
  /** A solid box: its six faces filled, each lit by how squarely it faces the camera (and
   * depth-shaded). */
  void
  drawBox(const OrientedBox& box, const Colour& colour);
  /** The box's twelve edges. */
  void
  drawBoxEdges(const OrientedBox& box, const Colour& colour, float thickness_px = 1.f,
               bool depth_test = false);
  /** Text with its baseline's left end offset_px from the projected point (no depth). */
  void
  drawLabel(const Eigen::Vector3f& point, const std::string& text, const Colour& colour,
            double scale, const Eigen::Vector2i& offset_px = Eigen::Vector2i(6, -6));

private:
  Canvas& canvas_;
  Camera camera_;
  bool shading_ = false;
  float near_depth_ = 0.f;
  float far_depth_ = 1.f;
  float far_brightness_ = 0.35f;
};

}  // namespace pcl_grasp
