#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/render/confusion_matrix_figure.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pcl_grasp
{
namespace
{
constexpr Colour kGrid{180, 180, 185};
constexpr Colour kHeader{60, 60, 66};
}  // namespace

void
ConfusionMatrixData::validate() const
{
  if (truth_labels.empty() || predicted_labels.empty())
    throw ParameterError("ConfusionMatrixData: no labels");
  if (counts.size() != truth_labels.size())
    throw ParameterError("ConfusionMatrixData: " + std::to_string(counts.size()) +
                         " rows of counts for " + std::to_string(truth_labels.size()) +
                         " truth labels");
  for (const auto& row : counts)
    if (row.size() != predicted_labels.size())
      throw ParameterError("ConfusionMatrixData: a row of " + std::to_string(row.size()) +
                           " counts for " + std::to_string(predicted_labels.size()) +
                           " predicted labels");
}

std::size_t
ConfusionMatrixData::total() const
{
  std::size_t sum = 0;
  for (const auto& row : counts)
    for (const auto n : row)
      sum += n;
  return sum;
}

double
ConfusionMatrixData::diagonalAccuracy() const
{
  const std::size_t sum = total();
  if (sum == 0)
    return std::numeric_limits<double>::quiet_NaN();
  std::size_t correct = 0;
  for (std::size_t r = 0; r < counts.size() && r < truth_labels.size(); ++r)
    for (std::size_t c = 0; c < counts[r].size() && c < predicted_labels.size(); ++c)
      if (truth_labels[r] == predicted_labels[c])
        correct += counts[r][c];
  return static_cast<double>(correct) / static_cast<double>(sum);
}

ConfusionMatrixFigure::ConfusionMatrixFigure() : ConfusionMatrixFigure(Parameters{}) {}

ConfusionMatrixFigure::ConfusionMatrixFigure(const Parameters& parameters)
{
  setParameters(parameters);
}

void
ConfusionMatrixFigure::setParameters(const Parameters& parameters)
{
  if (parameters.width < 200 || parameters.height < 200 || parameters.width > Canvas::kMaxSize ||
      parameters.height > Canvas::kMaxSize)
    throw ParameterError(std::string(getClassName()) + ": width and height must lie in [200, " +
                         std::to_string(Canvas::kMaxSize) + "]");
  if (!(parameters.text_scale >= 0.0 && parameters.text_scale <= 10.0))
    throw ParameterError(std::string(getClassName()) + ": text_scale must lie in [0, 10]");
  parameters_ = parameters;
}

double
ConfusionMatrixFigure::textScale() const
{
  return parameters_.text_scale > 0.0
             ? parameters_.text_scale
             : std::clamp(std::min(parameters_.width, parameters_.height) / 1200.0, 0.35, 2.0);
}

ConfusionMatrixFigure::Layout
ConfusionMatrixFigure::layout(const ConfusionMatrixData& data) const
{
  const double scale = textScale();
  const int text_height = Canvas::textSize("Ag", scale).y();
  const int line_height = static_cast<int>(std::lround(text_height * 2.0)) + 2;
  int label_width = Canvas::textSize("truth \\ predicted", scale).x();
  for (const auto& label : data.truth_labels)
    label_width = std::max(label_width, Canvas::textSize(label, scale).x());
  Layout out;
  out.left = std::min(label_width + 24, parameters_.width / 2);
  out.top = 3 * line_height + line_height / 2;  // two title lines and the column labels
  const int rows = static_cast<int>(data.truth_labels.size());
  const int columns = static_cast<int>(data.predicted_labels.size());
  out.cell_width = std::max(1, (parameters_.width - out.left - 12) / columns);
  out.cell_height = std::max(1, (parameters_.height - out.top - 12) / rows);
  return out;
}

cv::Rect
ConfusionMatrixFigure::cellRect(const ConfusionMatrixData& data, std::size_t row,
                                std::size_t column) const
{
  data.validate();
  if (row >= data.truth_labels.size() || column >= data.predicted_labels.size())
    throw ParameterError(std::string(getClassName()) + ": cell (" + std::to_string(row) + ", " +
                         std::to_string(column) + ") outside the matrix");
  const Layout l = layout(data);
  return {l.left + static_cast<int>(column) * l.cell_width,
          l.top + static_cast<int>(row) * l.cell_height, l.cell_width, l.cell_height};
}

Canvas
ConfusionMatrixFigure::render(const ConfusionMatrixData& data) const
{
  data.validate();
  const double scale = textScale();
  const int text_height = Canvas::textSize("Ag", scale).y();
  const int line_height = static_cast<int>(std::lround(text_height * 2.0)) + 2;
  const Layout l = layout(data);
  Canvas canvas(parameters_.width, parameters_.height, palette::kWhite);

  const double accuracy = std::isnan(data.accuracy) ? data.diagonalAccuracy() : data.accuracy;
  char accuracy_text[96];
  if (std::isnan(accuracy))
    std::snprintf(accuracy_text, sizeof(accuracy_text), "accuracy -   (%zu test rows)",
                  data.total());
  else
    std::snprintf(accuracy_text, sizeof(accuracy_text), "accuracy %.1f%%   (%zu test rows)",
                  100.0 * accuracy, data.total());
  canvas.drawText(Canvas::fitText(data.title.empty() ? "confusion matrix" : data.title,
                                  1.15 * scale, parameters_.width - 24, 2),
                  {12, line_height}, 1.15 * scale, palette::kBlack, 2);
  canvas.drawText(accuracy_text, {12, 2 * line_height}, scale, kHeader);
  canvas.drawText(Canvas::fitText("truth \\ predicted", scale, l.left - 8), {8, l.top - 8}, scale,
                  kHeader);

  std::size_t largest = 0;
  for (const auto& row : data.counts)
    for (const auto n : row)
      largest = std::max(largest, n);

  for (std::size_t c = 0; c < data.predicted_labels.size(); ++c) {
    const std::string text = Canvas::fitText(data.predicted_labels[c], scale, l.cell_width - 6);
    const int x = l.left + static_cast<int>(c) * l.cell_width +
                  (l.cell_width - Canvas::textSize(text, scale).x()) / 2;
    canvas.drawText(text, {x, l.top - 8}, scale, kHeader);
  }
  for (std::size_t r = 0; r < data.truth_labels.size(); ++r) {
    const int y = l.top + static_cast<int>(r) * l.cell_height;
    canvas.drawText(Canvas::fitText(data.truth_labels[r], scale, l.left - 16),
                    {8, y + (l.cell_height + text_height) / 2}, scale, kHeader);
    for (std::size_t c = 0; c < data.predicted_labels.size(); ++c) {
      const std::size_t count = data.counts[r][c];
      const float t = largest > 0 ? static_cast<float>(count) / static_cast<float>(largest) : 0.f;
      const int x = l.left + static_cast<int>(c) * l.cell_width;
      canvas.fillRectangle(x, y, l.cell_width, l.cell_height,
                           palette::kWhite.mixed(parameters_.high_colour, t));
      canvas.drawRectangle(x, y, l.cell_width + 1, l.cell_height + 1, kGrid, 1);
      const std::string number = std::to_string(count);
      const Eigen::Vector2i size = Canvas::textSize(number, 1.2 * scale, 2);
      canvas.drawText(number,
                      {x + (l.cell_width - size.x()) / 2, y + (l.cell_height + size.y()) / 2},
                      1.2 * scale, t > 0.5f ? palette::kWhite : palette::kBlack, 2);
    }
  }
  return canvas;
}

}  // namespace pcl_grasp
