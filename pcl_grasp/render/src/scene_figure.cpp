#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/grasping/gripper_shape.h>
#include <pcl_grasp/render/scene_figure.h>
#include <pcl_grasp/render/scene_painter.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace pcl_grasp
{
namespace
{
constexpr float kDefaultFovRad = 60.f * static_cast<float>(M_PI / 180.0);
const Colour kHull{120, 200, 255};
const Colour kNoData{16, 16, 20};

std::string
text(const char* pattern, double value)
{
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), pattern, value);
  return buffer;
}

/** The frame's pixel colour: its own, or grey by depth (near 1 m bright, 3 m dark). */
Colour
pixelColour(const pcl::PointXYZRGBA& p, bool has_colour)
{
  if (!p.getVector3fMap().allFinite())
    return kNoData;
  if (has_colour)
    return {p.r, p.g, p.b};
  const float t = std::clamp((p.z - 0.5f) / 2.5f, 0.f, 1.f);
  return palette::kPoint.scaled(1.f - 0.7f * t);
}

void
drawGripper(ScenePainter& painter, const Grasp& grasp, const GripperModel& gripper)
{
  const GripperShape shape = GripperShape::fromGrasp(grasp, gripper);
  const Colour colour = grasp.feasible ? palette::kGripper : palette::kFailure;
  for (const auto& finger : shape.fingers)
    painter.drawBox(finger, colour);
  painter.drawBoxEdges(shape.palm, colour, 2.f);
  painter.drawArrow(shape.arrow_start, shape.arrow_end, palette::kApproach, 2.f, 10.f);
  painter.drawMarker(grasp.position, palette::kApproach, 3.f);
}

std::string
objectLine(const SceneObjectResult& object)
{
  std::string line = std::to_string(object.id) + ": ";
  if (!object.classified)
    return line + "not classified: " + object.error;
  const auto& r = object.result;
  double best = r.margins.empty() ? 0.0 : *std::max_element(r.margins.begin(), r.margins.end());
  line += r.label + text(" (margin %.2f), ", best) + std::to_string(object.segment.indices.size()) +
          " points; ";
  if (object.has_grasp) {
    line += object.grasp.strategy + text(" %.0f mm", 1000.0 * object.grasp.width) +
            (object.grasp.feasible ? "" : ", infeasible");
  }
  else
    line += "no grasp";
  if (!r.warnings.empty())
    line += "; " + r.warnings.front();
  return line;
}
}  // namespace

SceneFigure::SceneFigure() : SceneFigure(Parameters{}) {}

SceneFigure::SceneFigure(const Parameters& parameters) : parameters_(parameters)
{
  const std::string who = std::string(getClassName()) + ": ";
  if (parameters.panel_width < 160 || parameters.panel_width > 4000 ||
      parameters.panel_height < 120 || parameters.panel_height > 4000)
    throw ParameterError(who + "panel_width must lie in [160, 4000] and panel_height in "
                               "[120, 4000]");
  if (!(parameters.text_scale > 0.0 && parameters.text_scale <= 4.0))
    throw ParameterError(who + "text_scale must lie in (0, 4]");
  if (parameters.max_caption_lines < 1 || parameters.max_caption_lines > 200)
    throw ParameterError(who + "max_caption_lines must lie in [1, 200]");
}

Colour
SceneFigure::objectColour(int id)
{
  static const Colour colours[] = {{255, 80, 80},  {80, 220, 80},  {90, 140, 255},
                                   {255, 210, 60}, {230, 90, 230}, {60, 220, 220},
                                   {255, 150, 40}, {170, 120, 255}};
  return colours[(id < 0 ? 0 : id) % 8];
}

Camera
SceneFigure::frameCamera(const SceneFigureData& data) const
{
  const int width = parameters_.panel_width, height = parameters_.panel_height;
  float focal = (0.5f * height) / std::tan(0.5f * kDefaultFovRad);
  const auto& cloud = *data.cloud;
  if (cloud.isOrganized()) {
    // Least squares of (pixel - centre) = f (x / z) over the finite points, in frame pixels.
    const double cu = 0.5 * (cloud.width - 1.0), cv = 0.5 * (cloud.height - 1.0);
    double num = 0.0, den = 0.0;
    for (std::size_t i = 0; i < cloud.size(); i += 7) {
      const auto& p = cloud[i];
      if (!p.getVector3fMap().allFinite() || !(p.z > 0.f))
        continue;
      const double a = p.x / p.z, b = p.y / p.z;
      num += (double(i % cloud.width) - cu) * a + (double(i / cloud.width) - cv) * b;
      den += a * a + b * b;
    }
    if (den > 0.0 && num > 0.0)
      focal = static_cast<float>(num / den) * static_cast<float>(height) /
              static_cast<float>(cloud.height);
  }
  const float fov = 2.f * std::atan(0.5f * height / focal);
  const Eigen::Vector3f eye = Eigen::Vector3f::Zero();
  return Camera::perspective(eye, Eigen::Vector3f::UnitZ(), -Eigen::Vector3f::UnitY(), width,
                             height, fov);
}

Canvas
SceneFigure::renderFrameView(const SceneFigureData& data) const
{
  const int width = parameters_.panel_width, height = parameters_.panel_height;
  Canvas canvas(width, height, kNoData);
  const Camera camera = frameCamera(data);
  ScenePainter painter(canvas, camera);
  const auto& cloud = *data.cloud;
  const SceneResult& result = data.result;
  if (cloud.isOrganized()) {
    std::vector<int> owner(cloud.size(), -1);
    for (const auto& object : result.objects)
      for (const auto i : object.segment.indices)
        owner[i] = object.id;
    const auto at = [&](int x, int y) {
      const std::size_t u = std::min<std::size_t>(cloud.width - 1,
                                                  static_cast<std::size_t>(x) * cloud.width / width);
      const std::size_t v = std::min<std::size_t>(
          cloud.height - 1, static_cast<std::size_t>(y) * cloud.height / height);
      return v * cloud.width + u;
    };
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        const std::size_t i = at(x, y);
        Colour colour = pixelColour(cloud[i], data.has_colour);
        const int k = owner[i];
        if (k >= 0) {
          // The outline: a neighbour that is not this object's.
          const bool edge = (x == 0 || owner[at(x - 1, y)] != k) ||
                            (x + 1 == width || owner[at(x + 1, y)] != k) ||
                            (y == 0 || owner[at(x, y - 1)] != k) ||
                            (y + 1 == height || owner[at(x, y + 1)] != k);
          colour = edge ? objectColour(k) : colour.mixed(objectColour(k), 0.25f);
        }
        canvas.setPixel(x, y, colour);
      }
  }
  else {
    std::vector<int> owner(cloud.size(), -1);
    for (const auto& object : result.objects)
      for (const auto i : object.segment.indices)
        owner[i] = object.id;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const auto& p = cloud[i];
      if (!p.getVector3fMap().allFinite())
        continue;
      const Colour colour =
          owner[i] >= 0 ? objectColour(owner[i]) : pixelColour(p, data.has_colour);
      painter.drawPoint(p.getVector3fMap(), colour, 1.5f, false);
    }
  }
  if (result.table.found)
    painter.drawPolyline(result.table.hull, true, kHull, 1.5f);
  for (const auto& object : result.objects)
    if (object.has_grasp)
      drawGripper(painter, object.grasp, data.gripper);
  for (const auto& object : result.objects) {
    const Eigen::Vector3f top =
        object.segment.centroid +
        (object.segment.max_height_m - (result.table.height(object.segment.centroid))) *
            result.table.normal();
    const std::string label = std::to_string(object.id) + " " +
                              (object.classified ? object.result.label : std::string("?"));
    // Dark under light, readable on any colour.
    painter.drawLabel(top, label, palette::kBlack, parameters_.text_scale * 1.2,
                      Eigen::Vector2i(-9, -7));
    painter.drawLabel(top, label, palette::kWhite, parameters_.text_scale * 1.2,
                      Eigen::Vector2i(-10, -8));
  }
  canvas.drawText("camera", {8, 20}, parameters_.text_scale, palette::kText);
  return canvas;
}

Canvas
SceneFigure::renderTopView(const SceneFigureData& data) const
{
  const int width = parameters_.panel_width, height = parameters_.panel_height;
  Canvas canvas(width, height, palette::kBackground);
  const SceneResult& result = data.result;
  if (!result.table.found) {
    canvas.drawText("no table: " + result.table.problem, {8, 20}, parameters_.text_scale,
                    palette::kFailure);
    return canvas;
  }
  const auto& cloud = *data.cloud;
  const Eigen::Vector3f normal = result.table.normal();
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  for (const auto& v : result.table.hull)
    centre += v;
  centre /= static_cast<float>(result.table.hull.size());
  // The camera at the bottom of the image: image up runs from the camera's side away from it.
  const Eigen::Vector3f sensor = result.sensor_origin;
  Eigen::Vector3f away = centre - sensor;
  away -= away.dot(normal) * normal;
  if (!(away.norm() > 1e-6f))
    away = normal.unitOrthogonal();
  away.normalize();
  const Eigen::Vector3f side = away.cross(normal);
  // Centred on the objects (20 cm around them), or on the whole table when it holds none.
  std::vector<Eigen::Vector3f> shown;
  float margin = 0.f;
  for (const auto& object : result.objects)
    for (const auto& corner : object.segment.box.corners())
      shown.push_back(corner);
  if (shown.empty())
    shown = result.table.hull;
  else
    margin = 0.2f;
  Eigen::Vector2f lo = Eigen::Vector2f::Constant(std::numeric_limits<float>::max()), hi = -lo;
  for (const auto& p : shown) {
    const Eigen::Vector2f q((p - centre).dot(side), (p - centre).dot(away));
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  lo.array() -= margin;
  hi.array() += margin;
  centre += 0.5f * (lo.x() + hi.x()) * side + 0.5f * (lo.y() + hi.y()) * away;
  const float extent = std::max({0.05f, 0.5f * (hi.x() - lo.x()),
                                 0.5f * (hi.y() - lo.y()) * float(width) / float(height)});
  const float metres_per_pixel = 2.f * extent / static_cast<float>(width);
  const Camera camera = Camera::orthographic(centre + 2.f * normal, centre, away, width, height,
                                             metres_per_pixel);
  ScenePainter painter(canvas, camera);
  for (std::size_t k = 0; k < result.table.inliers.size(); k += 13)
    painter.drawPoint((*data.cloud)[result.table.inliers[k]].getVector3fMap(),
                      palette::kPoint.scaled(0.45f), 1.f, false);
  painter.drawPolyline(result.table.hull, true, kHull, 1.5f);
  for (const auto& object : result.objects) {
    const Colour colour = objectColour(object.id);
    for (std::size_t k = 0; k < object.segment.indices.size(); k += 2)
      painter.drawPoint(cloud[object.segment.indices[k]].getVector3fMap(), colour, 1.2f, false);
  }
  for (const auto& object : result.objects)
    if (object.has_grasp)
      drawGripper(painter, object.grasp, data.gripper);
  for (const auto& object : result.objects)
    painter.drawLabel(object.segment.centroid,
                      std::to_string(object.id) + " " +
                          (object.classified ? object.result.label : std::string("?")),
                      palette::kText, parameters_.text_scale * 1.2, Eigen::Vector2i(12, -12));
  canvas.drawText("table from above (camera at the bottom)", {8, 20}, parameters_.text_scale,
                  palette::kText);
  return canvas;
}

Canvas
SceneFigure::render(const SceneFigureData& data) const
{
  if (!data.cloud)
    throw InputError(std::string(getClassName()) + ": no cloud to draw");
  const SceneResult& result = data.result;
  std::vector<std::pair<std::string, Colour>> lines;
  lines.push_back({data.name, palette::kText});
  if (result.table.found) {
    const Eigen::Vector4f& c = result.table.coefficients;
    char line[160];
    std::snprintf(line, sizeof(line), "table (%.3f, %.3f, %.3f, %.3f), %zu inliers; %zu objects",
                  c[0], c[1], c[2], c[3], result.table.inliers.size(), result.objects.size());
    lines.push_back({line, palette::kText});
  }
  for (const auto& object : result.objects)
    lines.push_back({objectLine(object), objectColour(object.id)});
  for (const auto& warning : result.warnings)
    lines.push_back({"warning: " + warning, palette::kFailure});
  if (parameters_.show_timings) {
    std::string times = "times (ms):";
    for (const auto& [stage, ms] : result.timings_ms)
      times += " " + stage + text(" %.1f", ms);
    lines.push_back({times, palette::kDimText});
  }
  if (static_cast<int>(lines.size()) > parameters_.max_caption_lines) {
    const std::size_t dropped = lines.size() - parameters_.max_caption_lines + 1;
    lines.resize(parameters_.max_caption_lines - 1);
    lines.push_back({"(" + std::to_string(dropped) + " more lines)", palette::kDimText});
  }
  const int line_height = Canvas::textSize("Ag", parameters_.text_scale).y() + 8;
  const int caption_height = 12 + static_cast<int>(lines.size()) * line_height;
  const int width = 2 * parameters_.panel_width;
  Canvas figure(width, parameters_.panel_height + caption_height, palette::kCaptionBackground);
  figure.drawCanvas(renderFrameView(data), 0, 0);
  figure.drawCanvas(renderTopView(data), parameters_.panel_width, 0);
  for (std::size_t i = 0; i < lines.size(); ++i)
    figure.drawText(Canvas::fitText(lines[i].first, parameters_.text_scale, width - 16),
                    {8, parameters_.panel_height + 6 + static_cast<int>(i + 1) * line_height - 6},
                    parameters_.text_scale, lines[i].second);
  return figure;
}

}  // namespace pcl_grasp
