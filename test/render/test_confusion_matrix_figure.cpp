#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/render/confusion_matrix_figure.h>

#include <gtest/gtest.h>

#include <cmath>

using pcl_grasp::ConfusionMatrixData;
using pcl_grasp::ConfusionMatrixFigure;

namespace
{
ConfusionMatrixData
twoByTwo()
{
  ConfusionMatrixData data;
  data.truth_labels = {"bottle", "mug"};
  data.predicted_labels = {"bottle", "mug"};
  data.counts = {{40, 2}, {5, 10}};
  data.title = "test";
  return data;
}

int
brightness(const pcl_grasp::Canvas& canvas, const cv::Rect& cell)
{
  // A corner of the cell, away from its number and its grid line.
  const pcl_grasp::Colour c = canvas.getPixel(cell.x + 3, cell.y + 3);
  return c.r + c.g + c.b;
}
}  // namespace

TEST(ConfusionMatrixFigure, LargerCountIsShadedDarker)
{
  const ConfusionMatrixData data = twoByTwo();
  const ConfusionMatrixFigure figure;
  const auto canvas = figure.render(data);
  EXPECT_EQ(canvas.getWidth(), 700);
  EXPECT_EQ(canvas.getHeight(), 600);
  const int b40 = brightness(canvas, figure.cellRect(data, 0, 0));
  const int b10 = brightness(canvas, figure.cellRect(data, 1, 1));
  const int b5 = brightness(canvas, figure.cellRect(data, 1, 0));
  const int b2 = brightness(canvas, figure.cellRect(data, 0, 1));
  EXPECT_LT(b40, b10);
  EXPECT_LT(b10, b5);
  EXPECT_LT(b5, b2);
  // The largest count gets the full colour.
  const cv::Rect top_left = figure.cellRect(data, 0, 0);
  EXPECT_EQ(canvas.getPixel(top_left.x + 3, top_left.y + 3), figure.getParameters().high_colour);
}

TEST(ConfusionMatrixFigure, CellsTileTheMatrixInRowsOfTruth)
{
  const ConfusionMatrixData data = twoByTwo();
  const ConfusionMatrixFigure figure;
  const cv::Rect a = figure.cellRect(data, 0, 0), b = figure.cellRect(data, 0, 1),
                 c = figure.cellRect(data, 1, 0);
  EXPECT_EQ(b.x, a.x + a.width);
  EXPECT_EQ(b.y, a.y);
  EXPECT_EQ(c.y, a.y + a.height);
  EXPECT_EQ(c.x, a.x);
  EXPECT_LE(b.x + b.width, 700);
  EXPECT_LE(c.y + c.height, 600);
  EXPECT_THROW(figure.cellRect(data, 2, 0), pcl_grasp::ParameterError);
}

TEST(ConfusionMatrixData, AccuracyCountsMatchingLabels)
{
  ConfusionMatrixData data;
  data.truth_labels = {"bottle", "other"};
  data.predicted_labels = {"bottle", "unknown"};
  data.counts = {{8, 2}, {1, 9}};
  EXPECT_EQ(data.total(), 20u);
  EXPECT_DOUBLE_EQ(data.diagonalAccuracy(), 8.0 / 20.0);
}

TEST(ConfusionMatrixData, RejectsRaggedCounts)
{
  ConfusionMatrixData data = twoByTwo();
  data.counts[1].pop_back();
  EXPECT_THROW(data.validate(), pcl_grasp::ParameterError);
  EXPECT_THROW(ConfusionMatrixFigure().render(data), pcl_grasp::ParameterError);
  data.truth_labels.clear();
  EXPECT_THROW(data.validate(), pcl_grasp::ParameterError);
}
