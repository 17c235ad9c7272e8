#pragma once

#include <pcl_grasp/render/canvas.h>
#include <pcl_grasp/render/colour.h>

#include <opencv2/core.hpp>

#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace pcl_grasp
{
/** A confusion matrix to draw: counts[row][column], rows the true labels, columns the predicted
 * ones (the two lists may differ, e.g. "other" is only a truth and "unknown" only a
 * prediction). */
struct ConfusionMatrixData
{
  std::vector<std::string> truth_labels;
  std::vector<std::string> predicted_labels;
  std::vector<std::vector<std::size_t>> counts;
  /** First line of the title, e.g. "ours rbf cv full, 3 classes". */
  std::string title;
  /** Shown in the title as a percentage; NaN: computed from the diagonal. */
  double accuracy = std::numeric_limits<double>::quiet_NaN();

  /** Throws ParameterError unless both label lists are non-empty and counts has one row of
   * predicted_labels.size() counts per truth label. */
  void
  validate() const;
  std::size_t
  total() const;
  /** The share of the total in cells whose truth and predicted labels are equal (NaN for an
   * empty matrix). */
  double
  diagonalAccuracy() const;
};

/** The confusion matrix as an image: rows are the true labels, columns the predicted ones, each
 * cell shaded from white (0) to high_colour (the largest count) with its count printed, and the
 * accuracy in the title.
 *
 * \code
 * pcl_grasp::ConfusionMatrixFigure().render(data).savePng("confusion.png");
 * \endcode */
class ConfusionMatrixFigure
{
public:
  using Ptr = std::shared_ptr<ConfusionMatrixFigure>;
  using ConstPtr = std::shared_ptr<const ConfusionMatrixFigure>;

  struct Parameters
  {
    int width = 700;   ///< px, in [200, Canvas::kMaxSize]
    int height = 600;  ///< px, in [200, Canvas::kMaxSize]
    Colour high_colour{25, 60, 140};
    double text_scale = 0.0;  ///< 0: min(width, height) / 1200 (0.5 at 600 px)
  };

  ConfusionMatrixFigure();
  /** Throws ParameterError naming the field out of range. */
  explicit ConfusionMatrixFigure(const Parameters& parameters);

  void
  setParameters(const Parameters& parameters);
  const Parameters&
  getParameters() const
  {
    return parameters_;
  }

  /** Throws what ConfusionMatrixData::validate throws. */
  Canvas
  render(const ConfusionMatrixData& data) const;

  /** Where render puts cell (truth row, predicted column) for that data. */
  cv::Rect
  cellRect(const ConfusionMatrixData& data, std::size_t row, std::size_t column) const;

  static const char*
  getClassName()
  {
    return "ConfusionMatrixFigure";
  }

private:
  struct Layout
  {
    int left = 0, top = 0, cell_width = 0, cell_height = 0;
  };
  Layout
  layout(const ConfusionMatrixData& data) const;
  double
  textScale() const;

  Parameters parameters_;
};

}  // namespace pcl_grasp
