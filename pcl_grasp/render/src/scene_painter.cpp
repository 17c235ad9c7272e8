#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/render/scene_painter.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl_grasp
{
ScenePainter::ScenePainter(Canvas& canvas, const Camera& camera) : canvas_(canvas), camera_(camera)
{}

void
ScenePainter::setDepthShading(float near_depth, float far_depth, float far_brightness)
{
  if (!(std::isfinite(near_depth) && std::isfinite(far_depth) && near_depth < far_depth))
    throw ParameterError("ScenePainter: depth shading needs finite near_depth < far_depth");
  if (!(far_brightness >= 0.f && far_brightness <= 1.f))
    throw ParameterError("ScenePainter: far_brightness must lie in [0, 1]");
  shading_ = true;
  near_depth_ = near_depth;
  far_depth_ = far_depth;
  far_brightness_ = far_brightness;
}

void
ScenePainter::fitDepthShading(const pcl::PointCloud<pcl::PointXYZ>& cloud, float far_brightness)
{
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  for (const auto& p : cloud) {
    const Eigen::Vector3f point = p.getVector3fMap();
    if (!point.allFinite())
      continue;
    const float depth = camera_.toView(point).z();
    lo = std::min(lo, depth);
    hi = std::max(hi, depth);
  }
  if (std::isfinite(lo) && std::isfinite(hi) && lo < hi)
    setDepthShading(lo, hi, far_brightness);
  else
    shading_ = false;
}

Colour
ScenePainter::shade(const Colour& colour, float depth) const
{
  if (!shading_)
    return colour;
  const float t = std::clamp((depth - near_depth_) / (far_depth_ - near_depth_), 0.f, 1.f);
  return colour.scaled(1.f - t * (1.f - far_brightness_));
}

bool
ScenePainter::drawPoint(const Eigen::Vector3f& point, const Colour& colour, float radius_px,
                        bool shaded)
{
  Eigen::Vector2f pixel;
  float depth;
  if (!camera_.project(point, pixel, depth))
    return false;
  canvas_.drawSplat(pixel, depth, radius_px, shaded ? shade(colour, depth) : colour);
  return true;
}

void
ScenePainter::drawPoints(const pcl::PointCloud<pcl::PointXYZ>& cloud, const Colour& colour,
                         float radius_px, const pcl::Indices* indices)
{
  if (indices) {
    for (const int i : *indices)
      if (i >= 0 && static_cast<std::size_t>(i) < cloud.size())
        drawPoint(cloud[i].getVector3fMap(), colour, radius_px);
    return;
  }
  for (const auto& p : cloud)
    drawPoint(p.getVector3fMap(), colour, radius_px);
}

bool
ScenePainter::drawMarker(const Eigen::Vector3f& point, const Colour& colour, float radius_px,
                         const Colour& outline)
{
  Eigen::Vector2f pixel;
  float depth;
  if (!camera_.project(point, pixel, depth))
    return false;
  canvas_.drawDisc(pixel, radius_px + 1.f, outline);
  canvas_.drawDisc(pixel, radius_px, colour);
  return true;
}

void
ScenePainter::drawLine(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Colour& colour,
                       float thickness_px, bool depth_test)
{
  Eigen::Vector3f va = camera_.toView(a), vb = camera_.toView(b);
  if (!va.allFinite() || !vb.allFinite())
    return;
  if (camera_.getProjection() == Camera::Projection::perspective) {
    // Clip at (slightly beyond) the near plane so that both ends project.
    const float near = 2.f * Camera::kNearDepth;
    if (va.z() < near && vb.z() < near)
      return;
    if (va.z() < near)
      va = vb + (va - vb) * ((vb.z() - near) / (vb.z() - va.z()));
    else if (vb.z() < near)
      vb = va + (vb - va) * ((va.z() - near) / (va.z() - vb.z()));
  }
  Eigen::Vector2f pa, pb;
  if (!camera_.projectView(va, pa) || !camera_.projectView(vb, pb))
    return;
  canvas_.drawLine(pa, va.z(), pb, vb.z(), colour, thickness_px, depth_test);
}

void
ScenePainter::drawPolyline(const std::vector<Eigen::Vector3f>& points, bool closed,
                           const Colour& colour, float thickness_px, bool depth_test)
{
  for (std::size_t i = 1; i < points.size(); ++i)
    drawLine(points[i - 1], points[i], colour, thickness_px, depth_test);
  if (closed && points.size() > 2)
    drawLine(points.back(), points.front(), colour, thickness_px, depth_test);
}

void
ScenePainter::drawArrow(const Eigen::Vector3f& from, const Eigen::Vector3f& to,
                        const Colour& colour, float thickness_px, float head_px, bool depth_test)
{
  drawLine(from, to, colour, thickness_px, depth_test);
  Eigen::Vector2f pa, pb;
  float da, db;
  if (!camera_.project(from, pa, da) || !camera_.project(to, pb, db))
    return;
  const Eigen::Vector2f d = pb - pa;
  if (!(d.norm() > 1e-3f))
    return;
  const Eigen::Vector2f back = -d.normalized() * std::min(head_px, d.norm());
  const float angle = 0.45f;  // about 26 degrees each side
  const float c = std::cos(angle), s = std::sin(angle);
  const Eigen::Vector2f left(c * back.x() - s * back.y(), s * back.x() + c * back.y());
  const Eigen::Vector2f right(c * back.x() + s * back.y(), -s * back.x() + c * back.y());
  canvas_.drawLine(pb, db, pb + left, db, colour, thickness_px, depth_test);
  canvas_.drawLine(pb, db, pb + right, db, colour, thickness_px, depth_test);
}

void
ScenePainter::drawCircle(const Eigen::Vector3f& centre, const Eigen::Vector3f& normal,
                         float radius, const Colour& colour, float thickness_px, bool depth_test,
                         int segments)
{
  if (!(normal.norm() > 0.f) || !(radius > 0.f) || !centre.allFinite())
    return;
  const Eigen::Vector3f n = normal.normalized();
  const Eigen::Vector3f helper =
      std::abs(n.x()) < 0.9f ? Eigen::Vector3f::UnitX() : Eigen::Vector3f::UnitY();
  const Eigen::Vector3f u = n.cross(helper).normalized();
  const Eigen::Vector3f v = n.cross(u);
  const int count = std::clamp(segments, 3, 4096);
  std::vector<Eigen::Vector3f> points;
  points.reserve(count);
  for (int i = 0; i < count; ++i) {
    const float angle = 2.f * static_cast<float>(M_PI) * static_cast<float>(i) /
                        static_cast<float>(count);
    points.push_back(centre + radius * (std::cos(angle) * u + std::sin(angle) * v));
  }
  drawPolyline(points, true, colour, thickness_px, depth_test);
}

void
ScenePainter::drawBox(const OrientedBox& box, const Colour& colour)
{
  const auto corners = box.corners();
  for (int axis = 0; axis < 3; ++axis)
    for (const int side : {0, 1}) {
      const int fixed = side << axis;
      const int b = 1 << ((axis + 1) % 3), c = 1 << ((axis + 2) % 3);
      const int face[4] = {fixed, fixed | b, fixed | b | c, fixed | c};
      const Eigen::Vector3f normal = box.rotation.col(axis) * (side ? 1.f : -1.f);
      Eigen::Vector3f face_centre = Eigen::Vector3f::Zero();
      for (const int k : face)
        face_centre += 0.25f * corners[k];
      const float facing = -normal.dot(camera_.rayDirection(face_centre));
      if (facing <= 0.f)
        continue;  // a back face: the front ones cover it
      const Colour lit = colour.scaled(0.45f + 0.55f * facing);
      Eigen::Vector2f pixel[4];
      float depth[4];
      bool visible = true;
      for (int i = 0; i < 4; ++i)
        visible = visible && camera_.project(corners[face[i]], pixel[i], depth[i]);
      if (!visible)
        continue;
      const float mean_depth = 0.25f * (depth[0] + depth[1] + depth[2] + depth[3]);
      const Colour shaded = shade(lit, mean_depth);
      canvas_.drawTriangle(pixel[0], depth[0], pixel[1], depth[1], pixel[2], depth[2], shaded);
      canvas_.drawTriangle(pixel[0], depth[0], pixel[2], depth[2], pixel[3], depth[3], shaded);
    }
}

void
ScenePainter::drawBoxEdges(const OrientedBox& box, const Colour& colour, float thickness_px,
                           bool depth_test)
{
  const auto corners = box.corners();
  for (int k = 0; k < 8; ++k)
    for (int axis = 0; axis < 3; ++axis)
      if (!(k & (1 << axis)))
        drawLine(corners[k], corners[k | (1 << axis)], colour, thickness_px, depth_test);
}

void
ScenePainter::drawLabel(const Eigen::Vector3f& point, const std::string& text,
                        const Colour& colour, double scale, const Eigen::Vector2i& offset_px)
{
  Eigen::Vector2f pixel;
  float depth;
  if (!camera_.project(point, pixel, depth))
    return;
  const Eigen::Vector2f origin = pixel + offset_px.cast<float>();
  if (!(std::abs(origin.x()) < 1e6f && std::abs(origin.y()) < 1e6f))
    return;
  canvas_.drawText(text,
                   Eigen::Vector2i(static_cast<int>(std::floor(origin.x())),
                                   static_cast<int>(std::floor(origin.y()))),
                   scale, colour);
}

}  // namespace pcl_grasp
