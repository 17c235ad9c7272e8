#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/render/object_sheet.h>

#include <algorithm>
#include <cmath>

namespace pcl_grasp
{
namespace
{
constexpr Colour kTileBorder{70, 70, 78};
}  // namespace

ObjectSheet::ObjectSheet() : ObjectSheet(Parameters{}) {}

ObjectSheet::ObjectSheet(const Parameters& parameters) { setParameters(parameters); }

void
ObjectSheet::setParameters(const Parameters& parameters)
{
  const std::string prefix = std::string(getClassName()) + ": ";
  if (parameters.columns < 0 || parameters.columns > 1000)
    throw ParameterError(prefix + "columns must lie in [0, 1000]");
  if (parameters.tile_width < 64 || parameters.tile_width > 4000 || parameters.tile_height < 64 ||
      parameters.tile_height > 4000)
    throw ParameterError(prefix + "tile_width and tile_height must lie in [64, 4000]");
  if (!(parameters.point_radius_px >= 0.f && parameters.point_radius_px <= 50.f))
    throw ParameterError(prefix + "point_radius_px must lie in [0, 50]");
  if (parameters.frame_px < 1 || parameters.frame_px > 50)
    throw ParameterError(prefix + "frame_px must lie in [1, 50]");
  parameters_ = parameters;
}

std::pair<int, int>
ObjectSheet::gridSize(std::size_t entries) const
{
  const std::size_t n = std::max<std::size_t>(entries, 1);
  std::size_t columns = parameters_.columns > 0
                            ? static_cast<std::size_t>(parameters_.columns)
                            : static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n))));
  columns = std::min(columns, n);
  const std::size_t rows = (n + columns - 1) / columns;
  return {static_cast<int>(columns), static_cast<int>(std::min<std::size_t>(rows, 1u << 30))};
}

bool
ObjectSheet::isMisclassified(const std::string& truth, const std::string& predicted,
                             const std::vector<std::string>& classes)
{
  return std::find(classes.begin(), classes.end(), truth) != classes.end() && predicted != truth;
}

Canvas
ObjectSheet::renderTile(const SheetEntry& entry) const
{
  const int w = parameters_.tile_width, h = parameters_.tile_height;
  const double scale = std::clamp(w / 750.0, 0.3, 1.2);
  const int text_height = Canvas::textSize("Ag", scale).y();
  const int line_height = static_cast<int>(std::lround(text_height * 1.9)) + 1;
  const int caption_height = 2 * line_height + line_height / 2;
  Canvas tile(w, h, palette::kBackground);

  const bool wrong = entry.error.empty() &&
                     isMisclassified(entry.truth, entry.data.label, parameters_.classes);
  std::string result_text;
  Colour result_colour = palette::kText;
  if (!entry.error.empty()) {
    result_text = "error: " + entry.error;
    result_colour = palette::kFailure;
  }
  else {
    ObjectFigure::Parameters figure;
    figure.point_radius_px = parameters_.point_radius_px;
    figure.marker_radius_px = std::max(1.f, 2.f * parameters_.point_radius_px);
    figure.show_gripper = parameters_.show_gripper;
    try {
      const Canvas view = ObjectFigure(figure).renderView(entry.data, parameters_.view, w,
                                                          std::max(1, h - caption_height));
      tile.drawCanvas(view, 0, 0);
    }
    catch (const Error& e) {
      result_text = std::string("error: ") + e.what();
      result_colour = palette::kFailure;
    }
    if (result_text.empty()) {
      const std::string predicted = entry.data.label.empty() ? "-" : entry.data.label;
      if (entry.truth.empty() || entry.truth == predicted)
        result_text = predicted;
      else
        result_text = entry.truth + " -> " + predicted;
      if (wrong)
        result_colour = palette::kMisclassified;
      else if (!entry.truth.empty() && entry.truth != predicted)
        result_colour = palette::kDimText;
    }
  }

  tile.fillRectangle(0, h - caption_height, w, caption_height, palette::kCaptionBackground);
  int baseline = h - caption_height + line_height / 2 + text_height + (line_height - text_height) / 2;
  tile.drawText(Canvas::fitText(entry.data.name, scale, w - 12, 1, true), {6, baseline}, scale,
                palette::kText);
  baseline += line_height;
  tile.drawText(Canvas::fitText(result_text, scale, w - 12), {6, baseline}, scale, result_colour,
                wrong ? 2 : 1);
  if (wrong)
    tile.drawRectangle(0, 0, w, h, palette::kMisclassified, parameters_.frame_px);
  else
    tile.drawRectangle(0, 0, w, h, kTileBorder, 1);
  return tile;
}

Canvas
ObjectSheet::render(const std::vector<SheetEntry>& entries) const
{
  if (entries.empty())
    throw ParameterError(std::string(getClassName()) + ": no objects to draw");
  const auto [columns, rows] = gridSize(entries.size());
  const long long width = static_cast<long long>(columns) * parameters_.tile_width;
  const long long height = static_cast<long long>(rows) * parameters_.tile_height;
  if (width > Canvas::kMaxSize || height > Canvas::kMaxSize)
    throw ParameterError(std::string(getClassName()) + ": " + std::to_string(entries.size()) +
                         " tiles in " + std::to_string(columns) + " columns make a " +
                         std::to_string(width) + "x" + std::to_string(height) +
                         " image, larger than " + std::to_string(Canvas::kMaxSize) +
                         " px (use smaller tiles or other columns)");
  Canvas sheet(static_cast<int>(width), static_cast<int>(height), palette::kCaptionBackground);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const int column = static_cast<int>(i % static_cast<std::size_t>(columns));
    const int row = static_cast<int>(i / static_cast<std::size_t>(columns));
    sheet.drawCanvas(renderTile(entries[i]), column * parameters_.tile_width,
                     row * parameters_.tile_height);
  }
  return sheet;
}

}  // namespace pcl_grasp
