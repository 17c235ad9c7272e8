#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/grasping/gripper_shape.h>
#include <pcl_grasp/render/object_figure.h>
#include <pcl_grasp/render/scene_painter.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace pcl_grasp
{
namespace
{
constexpr float kPerspectiveFovRad = 40.f * static_cast<float>(M_PI) / 180.f;
constexpr float kPerspectiveAzimuthRad = 35.f * static_cast<float>(M_PI) / 180.f;
constexpr float kPerspectiveElevationRad = 25.f * static_cast<float>(M_PI) / 180.f;
constexpr Colour kWarningText{240, 185, 90};
constexpr Colour kSeparator{70, 70, 78};

struct ViewAxes
{
  Eigen::Vector3f forward;
  Eigen::Vector3f up;
};

ViewAxes
viewAxes(FigureView view)
{
  switch (view) {
  case FigureView::front:
    return {Eigen::Vector3f::UnitY(), Eigen::Vector3f::UnitZ()};
  case FigureView::side:
    return {-Eigen::Vector3f::UnitX(), Eigen::Vector3f::UnitZ()};
  case FigureView::top:
    return {-Eigen::Vector3f::UnitZ(), Eigen::Vector3f::UnitY()};
  case FigureView::perspective:
    break;
  }
  const float c = std::cos(kPerspectiveElevationRad);
  const Eigen::Vector3f towards_eye(std::sin(kPerspectiveAzimuthRad) * c,
                                    -std::cos(kPerspectiveAzimuthRad) * c,
                                    std::sin(kPerspectiveElevationRad));
  return {-towards_eye, Eigen::Vector3f::UnitZ()};
}

std::string
viewTitle(FigureView view)
{
  switch (view) {
  case FigureView::front:
    return "front (along +Y; right +X, up +Z)";
  case FigureView::side:
    return "side (along -X; right +Y, up +Z)";
  case FigureView::top:
    return "top (along -Z; right +X, up +Y)";
  case FigureView::perspective:
    break;
  }
  return "perspective";
}

/** The arrow that shows where the camera saw the object from: pointing at the object's bounding
 * box from the camera's side, a box's half-diagonal long. False when there is no camera. */
bool
cameraArrow(const ObjectFigureData& data, Eigen::Vector3f& tail, Eigen::Vector3f& head)
{
  if (!data.sensor_origin || !data.sensor_origin->allFinite() || !data.cloud)
    return false;
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity());
  Eigen::Vector3f hi = -lo;
  for (const auto& p : *data.cloud)
    if (p.getVector3fMap().allFinite()) {
      lo = lo.cwiseMin(p.getVector3fMap());
      hi = hi.cwiseMax(p.getVector3fMap());
    }
  if (!(lo.array() <= hi.array()).all())
    return false;
  const Eigen::Vector3f centre = 0.5f * (lo + hi);
  const Eigen::Vector3f towards_camera = *data.sensor_origin - centre;
  const float radius = std::max(0.5f * (hi - lo).norm(), 1e-3f);
  if (!(towards_camera.norm() > 0.f))
    return false;
  const Eigen::Vector3f d = towards_camera.normalized();
  head = centre + 1.1f * radius * d;
  tail = centre + 2.1f * radius * d;
  return true;
}

/** Everything a view must show: the finite points, the gripper, markers and the cylinder. */
std::vector<Eigen::Vector3f>
scenePoints(const ObjectFigureData& data, bool with_gripper)
{
  std::vector<Eigen::Vector3f> points;
  if (data.cloud)
    for (const auto& p : *data.cloud) {
      const Eigen::Vector3f v = p.getVector3fMap();
      if (v.allFinite())
        points.push_back(v);
    }
  if (points.empty())
    throw InputError(std::string(ObjectFigure::getClassName()) + ": " + data.name +
                     ": no finite point to draw");
  if (with_gripper && data.has_grasp && data.grasp.position.allFinite() &&
      data.grasp.frame.allFinite())
    for (const auto& p : GripperShape::fromGrasp(data.grasp, data.gripper).extremePoints())
      points.push_back(p);
  for (const auto& marker : data.annotations.markers)
    if (marker.position.allFinite()) {
      points.push_back(marker.position);
      if (marker.direction.allFinite())
        points.push_back(marker.position + marker.direction);
    }
  Eigen::Vector3f camera_tail, camera_head;
  if (cameraArrow(data, camera_tail, camera_head)) {
    points.push_back(camera_tail);
    points.push_back(camera_head);
  }
  if (data.has_cylinder) {
    const CylinderOutline& c = data.cylinder;
    const Eigen::Vector3f d = c.axis_direction;
    const Eigen::Vector3f u =
        (std::abs(d.x()) < 0.9f ? d.cross(Eigen::Vector3f::UnitX()) : d.cross(Eigen::Vector3f::UnitY()))
            .normalized();
    const Eigen::Vector3f v = d.cross(u);
    for (const float h : {0.f, c.height})
      for (int k = 0; k < 8; ++k) {
        const float a = static_cast<float>(k) * static_cast<float>(M_PI) / 4.f;
        points.push_back(c.axis_point + h * d + c.radius * (std::cos(a) * u + std::sin(a) * v));
      }
  }
  return points;
}

Eigen::Vector3f
boxCentre(const std::vector<Eigen::Vector3f>& points)
{
  Eigen::Vector3f lo = points.front(), hi = points.front();
  for (const auto& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return 0.5f * (lo + hi);
}

/** Metres per pixel that fit the points into a width x height view along these axes. */
float
fitScale(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& centre,
         const ViewAxes& axes, int width, int height, float fill)
{
  const Eigen::Vector3f right = axes.forward.cross(axes.up).normalized();
  const Eigen::Vector3f up = right.cross(axes.forward);
  float half_x = 0.f, half_y = 0.f;
  for (const auto& p : points) {
    half_x = std::max(half_x, std::abs((p - centre).dot(right)));
    half_y = std::max(half_y, std::abs((p - centre).dot(up)));
  }
  const float scale = std::max(2.f * half_x / (fill * static_cast<float>(width)),
                               2.f * half_y / (fill * static_cast<float>(height)));
  return std::max(scale, 1e-6f);
}

std::string
format(const char* pattern, double value)
{
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), pattern, value);
  return buffer;
}

/** A round length for a scale bar of about target metres: 1, 2 or 5 times a power of ten. */
double
niceLength(double target)
{
  const double power = std::pow(10.0, std::floor(std::log10(target)));
  for (const double step : {5.0, 2.0, 1.0})
    if (step * power <= target)
      return step * power;
  return power;
}

void
drawScaleBar(Canvas& canvas, float metres_per_pixel, double text_scale)
{
  const double target = 0.22 * canvas.getWidth() * metres_per_pixel;
  if (!(target > 0.0) || !std::isfinite(target))
    return;
  const double length = niceLength(target);
  const int pixels = static_cast<int>(std::lround(length / metres_per_pixel));
  const int x = 12, y = canvas.getHeight() - 12;
  canvas.fillRectangle(x, y - 1, pixels, 2, palette::kText);
  canvas.fillRectangle(x, y - 5, 1, 9, palette::kText);
  canvas.fillRectangle(x + pixels - 1, y - 5, 1, 9, palette::kText);
  const double mm = length * 1000.0;
  const std::string text = mm >= 1.0 ? format("%g mm", mm) : format("%g um", mm * 1000.0);
  canvas.drawText(text, {x + 2, y - 8}, 0.85 * text_scale, palette::kText);
}

std::string
yesNo(bool value)
{
  return value ? "yes" : "no";
}

std::vector<CaptionLine>
captionLines(const ObjectFigureData& data, bool show_timings)
{
  std::vector<CaptionLine> lines;
  lines.push_back({data.name, palette::kWhite});
  std::string classification = "class: " + (data.label.empty() ? "-" : data.label) +
                               "    rejected: " + yesNo(data.rejected) + "    margins:";
  for (std::size_t i = 0; i < data.classes.size() && i < data.margins.size(); ++i)
    classification += (i ? ",  " : "  ") + data.classes[i] + " " + format("%+.3f", data.margins[i]);
  if (data.classes.empty())
    classification += " -";
  lines.push_back({classification, palette::kText});
  if (data.has_grasp) {
    const Grasp& g = data.grasp;
    lines.push_back({"grasp: " + (g.strategy.empty() ? "-" : g.strategy) + "    width " +
                         format("%.1f", 1000.0 * g.width) + " mm (max " +
                         format("%.0f", 1000.0 * data.gripper.max_opening) + ")    score " +
                         format("%.2f", g.score) + "    feasible: " + yesNo(g.feasible),
                     g.feasible ? palette::kText : palette::kFailure});
  }
  else
    lines.push_back({"grasp: none", palette::kFailure});
  lines.push_back(
      {data.sensor_origin ? "camera: known (arrow: seen from there)" : "camera: unknown",
       palette::kDimText});
  if (show_timings && !data.timings_ms.empty()) {
    std::string times = "times (ms):";
    for (const auto& [stage, ms] : data.timings_ms)
      times += "  " + stage + " " + format(ms < 10.0 ? "%.2f" : "%.1f", ms);
    lines.push_back({times, palette::kDimText});
  }
  constexpr std::size_t kMaxWarnings = 3;
  for (std::size_t i = 0; i < data.warnings.size() && i < kMaxWarnings; ++i)
    lines.push_back({"warning: " + data.warnings[i], kWarningText});
  if (data.warnings.size() > kMaxWarnings)
    lines.push_back({"(" + std::to_string(data.warnings.size() - kMaxWarnings) + " more warnings)",
                     kWarningText});
  for (const auto& line : data.annotations.caption_lines)
    lines.push_back(line);
  return lines;
}

void
drawLegend(Canvas& canvas, const ObjectFigureData& data, int x, int baseline, double scale)
{
  std::vector<std::pair<Colour, std::string>> items = {
      {palette::kPoint, "points (nearer = brighter)"},
      {palette::kHandle, "handle points"},
      {palette::kCylinder, "cylinder fit"},
      {palette::kGripper, "gripper"},
      {palette::kApproach, "approach, gripping point"}};
  if (data.sensor_origin)
    items.push_back({palette::kCamera, "camera direction"});
  if (!data.bucket_maxima.empty())
    items.insert(items.begin() + 2, {palette::kBucketMaximum, "rim bucket maxima"});
  if (!data.annotations.markers.empty())
    items.push_back({data.annotations.markers.front().colour, data.annotations.legend});
  const int box = std::max(6, Canvas::textSize("M", scale).y());
  for (const auto& [colour, text] : items) {
    if (x + box + 6 + Canvas::textSize(text, scale).x() > canvas.getWidth())
      break;
    canvas.fillRectangle(x, baseline - box, box, box, colour);
    canvas.drawText(text, {x + box + 6, baseline}, scale, palette::kText);
    x += box + 6 + Canvas::textSize(text, scale).x() + 3 * box;
  }
}
}  // namespace

std::string
toString(FigureView view)
{
  switch (view) {
  case FigureView::front:
    return "front";
  case FigureView::side:
    return "side";
  case FigureView::top:
    return "top";
  case FigureView::perspective:
    return "perspective";
  }
  return "perspective";
}

FigureView
parseFigureView(const std::string& name)
{
  for (const FigureView view :
       {FigureView::front, FigureView::side, FigureView::top, FigureView::perspective})
    if (toString(view) == name)
      return view;
  throw ParameterError("unknown view '" + name + "' (known: front, side, top, perspective)");
}

ObjectFigure::ObjectFigure() : ObjectFigure(Parameters{}) {}

ObjectFigure::ObjectFigure(const Parameters& parameters) { setParameters(parameters); }

void
ObjectFigure::setParameters(const Parameters& parameters)
{
  const std::string prefix = std::string(getClassName()) + ": ";
  if (parameters.width < 200 || parameters.width > Canvas::kMaxSize || parameters.height < 200 ||
      parameters.height > Canvas::kMaxSize)
    throw ParameterError(prefix + "width and height must lie in [200, " +
                         std::to_string(Canvas::kMaxSize) + "]");
  if (!(parameters.point_radius_px >= 0.f && parameters.point_radius_px <= 50.f))
    throw ParameterError(prefix + "point_radius_px must lie in [0, 50]");
  if (!(parameters.marker_radius_px >= 1.f && parameters.marker_radius_px <= 50.f))
    throw ParameterError(prefix + "marker_radius_px must lie in [1, 50]");
  if (!(parameters.far_brightness >= 0.f && parameters.far_brightness <= 1.f))
    throw ParameterError(prefix + "far_brightness must lie in [0, 1]");
  if (!(parameters.fill > 0.f && parameters.fill <= 1.f))
    throw ParameterError(prefix + "fill must lie in (0, 1]");
  if (!(parameters.text_scale >= 0.0 && parameters.text_scale <= 10.0))
    throw ParameterError(prefix + "text_scale must lie in [0, 10]");
  parameters_ = parameters;
}

double
ObjectFigure::textScale() const
{
  return parameters_.text_scale > 0.0 ? parameters_.text_scale
                                      : std::clamp(parameters_.width / 2400.0, 0.35, 1.5);
}

Camera
ObjectFigure::makeCamera(const ObjectFigureData& data, FigureView view, int width, int height,
                         float metres_per_pixel) const
{
  const std::vector<Eigen::Vector3f> points = scenePoints(data, parameters_.show_gripper);
  const Eigen::Vector3f centre = boxCentre(points);
  float radius = 0.f;
  for (const auto& p : points)
    radius = std::max(radius, (p - centre).norm());
  radius = std::max(radius, 1e-3f);
  const ViewAxes axes = viewAxes(view);
  if (view != FigureView::perspective) {
    const float scale = metres_per_pixel > 0.f
                            ? metres_per_pixel
                            : fitScale(points, centre, axes, width, height, parameters_.fill);
    return Camera::orthographic(centre - (2.f * radius + 0.1f) * axes.forward, centre, axes.up,
                                width, height, scale);
  }
  // The bounding sphere fits the narrower of the two fields of view.
  const float half_v = 0.5f * kPerspectiveFovRad;
  const float half_h = std::atan(std::tan(half_v) * static_cast<float>(width) /
                                 static_cast<float>(height));
  const float half = std::atan(parameters_.fill * std::tan(std::min(half_v, half_h)));
  const float distance = radius / std::sin(half);
  return Camera::perspective(centre - distance * axes.forward, centre, axes.up, width, height,
                             kPerspectiveFovRad);
}

void
ObjectFigure::drawScene(const ObjectFigureData& data, const Camera& camera, Canvas& canvas) const
{
  ScenePainter painter(canvas, camera);
  const auto& cloud = *data.cloud;
  painter.fitDepthShading(cloud, parameters_.far_brightness);

  std::vector<bool> is_handle(cloud.size(), false);
  for (const auto i : data.handle_indices)
    if (i >= 0 && static_cast<std::size_t>(i) < cloud.size())
      is_handle[i] = true;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    painter.drawPoint(cloud[i].getVector3fMap(), is_handle[i] ? palette::kHandle : palette::kPoint,
                      parameters_.point_radius_px);

  const float line = std::max(1.f, 0.75f * parameters_.point_radius_px);
  if (data.has_cylinder) {
    const CylinderOutline& c = data.cylinder;
    const Eigen::Vector3f bottom = c.axis_point, top = c.axis_point + c.height * c.axis_direction;
    painter.drawCircle(bottom, c.axis_direction, c.radius, palette::kCylinder, line);
    painter.drawCircle(top, c.axis_direction, c.radius, palette::kCylinder, line);
    // The silhouette lines: where the cylinder's side turns away from the viewer.
    const Eigen::Vector3f across = c.axis_direction.cross(camera.rayDirection(0.5f * (bottom + top)));
    if (across.norm() > 0.2f) {
      const Eigen::Vector3f offset = c.radius * across.normalized();
      painter.drawLine(bottom + offset, top + offset, palette::kCylinder, line);
      painter.drawLine(bottom - offset, top - offset, palette::kCylinder, line);
    }
  }

  if (parameters_.show_gripper && data.has_grasp && data.grasp.position.allFinite() &&
      data.grasp.frame.allFinite()) {
    const GripperShape shape = GripperShape::fromGrasp(data.grasp, data.gripper);
    painter.drawBox(shape.fingers[0], palette::kGripper);
    painter.drawBox(shape.fingers[1], palette::kGripper);
    painter.drawBoxEdges(shape.palm, palette::kGripper, line);
    painter.drawArrow(shape.arrow_start, shape.arrow_end, palette::kApproach, line + 1.f,
                      10.f + 2.f * line);
    painter.drawMarker(data.grasp.position, palette::kApproach, 1.f + line);
  }

  for (const auto& p : data.bucket_maxima)
    painter.drawMarker(p, palette::kBucketMaximum, parameters_.marker_radius_px);

  Eigen::Vector3f camera_tail, camera_head;
  if (cameraArrow(data, camera_tail, camera_head))
    painter.drawArrow(camera_tail, camera_head, palette::kCamera, line + 1.f, 10.f + 2.f * line);

  const double text_scale = 0.8 * textScale();
  for (const auto& marker : data.annotations.markers) {
    if (!marker.position.allFinite())
      continue;
    if (marker.direction.allFinite() && marker.direction.norm() > 0.f)
      painter.drawArrow(marker.position, marker.position + marker.direction, marker.colour, line,
                        8.f + 2.f * line);
    painter.drawMarker(marker.position, marker.colour, marker.radius_px);
    if (!marker.label.empty())
      painter.drawLabel(marker.position, marker.label, marker.colour, text_scale,
                        Eigen::Vector2i(static_cast<int>(marker.radius_px) + 4,
                                        -static_cast<int>(marker.radius_px) - 2));
  }
}

Canvas
ObjectFigure::renderView(const ObjectFigureData& data, FigureView view, int width,
                         int height) const
{
  const Camera camera = makeCamera(data, view, width, height);
  Canvas canvas(width, height, palette::kBackground);
  drawScene(data, camera, canvas);
  return canvas;
}

Canvas
ObjectFigure::render(const ObjectFigureData& data) const
{
  const int width = parameters_.width, height = parameters_.height;
  const double scale = textScale();
  const int text_height = Canvas::textSize("Ag", scale).y();
  const int line_height = static_cast<int>(std::lround(text_height * 2.0)) + 2;
  const int pad = line_height / 2;

  std::vector<CaptionLine> lines = captionLines(data, parameters_.show_timings);
  // The caption takes at most half the figure; lines that do not fit are dropped from the end.
  const int max_lines = std::max(1, (height / 2 - 2 * pad) / line_height - 1);
  if (static_cast<int>(lines.size()) > max_lines)
    lines.resize(max_lines);
  const int caption_height = 2 * pad + (static_cast<int>(lines.size()) + 1) * line_height;
  const int panels_height = height - caption_height;

  Canvas figure(width, height, palette::kBackground);
  const FigureView views[4] = {FigureView::front, FigureView::side, FigureView::top,
                               FigureView::perspective};
  const int xs[3] = {0, width / 2, width};
  const int ys[3] = {0, panels_height / 2, panels_height};
  const int title_height = line_height;

  // One scale for the three orthographic views, so that they can be compared.
  const std::vector<Eigen::Vector3f> points = scenePoints(data, parameters_.show_gripper);
  const Eigen::Vector3f centre = boxCentre(points);
  float ortho_scale = 0.f;
  for (int k = 0; k < 3; ++k) {
    const int w = xs[k % 2 + 1] - xs[k % 2];
    const int h = ys[k / 2 + 1] - ys[k / 2] - title_height;
    ortho_scale = std::max(ortho_scale, fitScale(points, centre, viewAxes(views[k]),
                                                 std::max(w, 1), std::max(h, 1),
                                                 parameters_.fill));
  }

  for (int k = 0; k < 4; ++k) {
    const int x = xs[k % 2], y = ys[k / 2];
    const int w = xs[k % 2 + 1] - x;
    const int h = ys[k / 2 + 1] - y;
    if (h - title_height < 1 || w < 1)
      continue;
    const bool ortho = views[k] != FigureView::perspective;
    const Camera camera =
        makeCamera(data, views[k], w, h - title_height, ortho ? ortho_scale : 0.f);
    Canvas view(w, h - title_height, palette::kBackground);
    drawScene(data, camera, view);
    if (ortho)
      drawScaleBar(view, ortho_scale, scale);
    figure.drawCanvas(view, x, y + title_height);
    figure.drawText(Canvas::fitText(viewTitle(views[k]), scale, w - 16), {x + 8, y + pad + text_height},
                    scale, palette::kDimText);
  }
  figure.fillRectangle(xs[1], 0, 1, panels_height, kSeparator);
  figure.fillRectangle(0, ys[1], width, 1, kSeparator);

  figure.fillRectangle(0, panels_height, width, caption_height, palette::kCaptionBackground);
  int baseline = panels_height + pad + text_height + (line_height - text_height) / 2;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    // The first line is the name, usually a path: its end matters most.
    figure.drawText(Canvas::fitText(lines[i].text, scale, width - 24, 1, i == 0), {12, baseline},
                    scale, lines[i].colour);
    baseline += line_height;
  }
  drawLegend(figure, data, 12, baseline, 0.9 * scale);
  return figure;
}

}  // namespace pcl_grasp
