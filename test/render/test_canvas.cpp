#include "render_test_helpers.h"
#include "test_support.h"

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/render/canvas.h>

#include <opencv2/imgcodecs.hpp>

#include <gtest/gtest.h>

using pcl_grasp::Canvas;
using pcl_grasp::Colour;

namespace
{
const Colour kRed{255, 0, 0};
const Colour kGreen{0, 255, 0};
const Colour kBlue{0, 0, 255};
const Colour kBlack{0, 0, 0};

int
countPixels(const Canvas& canvas, const Colour& colour)
{
  int n = 0;
  for (int y = 0; y < canvas.getHeight(); ++y)
    for (int x = 0; x < canvas.getWidth(); ++x)
      n += canvas.getPixel(x, y) == colour;
  return n;
}
}  // namespace

TEST(Canvas, ZBufferKeepsTheNearerSplatWhateverTheOrder)
{
  Canvas far_first(20, 20, kBlack), near_first(20, 20, kBlack);
  far_first.drawSplat({10.5f, 10.5f}, 2.f, 3.f, kRed);
  far_first.drawSplat({10.5f, 10.5f}, 1.f, 3.f, kGreen);
  near_first.drawSplat({10.5f, 10.5f}, 1.f, 3.f, kGreen);
  near_first.drawSplat({10.5f, 10.5f}, 2.f, 3.f, kRed);
  EXPECT_EQ(far_first.getPixel(10, 10), kGreen);
  EXPECT_EQ(near_first.getPixel(10, 10), kGreen);
  EXPECT_EQ(countPixels(near_first, kRed), 0);
  EXPECT_FLOAT_EQ(near_first.getDepth(10, 10), 1.f);
  EXPECT_EQ(pcl_grasp_test::pixelBytes(far_first), pcl_grasp_test::pixelBytes(near_first));
}

TEST(Canvas, SplatCoversThePixelCentresWithinItsRadius)
{
  Canvas canvas(20, 20, kBlack);
  canvas.drawSplat({10.5f, 10.5f}, 1.f, 3.f, kRed);
  // Integer offsets (dx, dy) with dx^2 + dy^2 <= 9, counted by hand: 1 + 4 * 3 + 4 * 4 = 29.
  EXPECT_EQ(countPixels(canvas, kRed), 29);
  EXPECT_EQ(canvas.getPixel(13, 10), kRed);
  EXPECT_EQ(canvas.getPixel(14, 10), kBlack);
  EXPECT_EQ(canvas.getPixel(12, 12), kRed);
  EXPECT_EQ(canvas.getPixel(13, 13), kBlack);
}

TEST(Canvas, TinySplatStillPaintsItsPixel)
{
  Canvas canvas(8, 8, kBlack);
  canvas.drawSplat({3.99f, 5.01f}, 1.f, 0.f, kRed);
  EXPECT_EQ(countPixels(canvas, kRed), 1);
  EXPECT_EQ(canvas.getPixel(3, 5), kRed);
}

TEST(Canvas, DepthTestedLineIsHiddenBehindANearerSplat)
{
  Canvas tested(30, 10, kBlack), overlay(30, 10, kBlack);
  for (Canvas* canvas : {&tested, &overlay})
    canvas->drawSplat({15.5f, 5.5f}, 1.f, 2.f, kGreen);
  tested.drawLine({0.5f, 5.5f}, 5.f, {29.5f, 5.5f}, 5.f, kRed, 1.f, true);
  overlay.drawLine({0.5f, 5.5f}, 5.f, {29.5f, 5.5f}, 5.f, kRed, 1.f, false);
  EXPECT_EQ(tested.getPixel(15, 5), kGreen);
  EXPECT_EQ(tested.getPixel(2, 5), kRed);
  EXPECT_EQ(overlay.getPixel(15, 5), kRed);
  // Without the depth test the line leaves the depth buffer alone.
  EXPECT_FLOAT_EQ(overlay.getDepth(2, 5), std::numeric_limits<float>::infinity());
  // One row, every column.
  EXPECT_EQ(countPixels(overlay, kRed), 30);
}

TEST(Canvas, LineFarOutsideIsClippedNotLooped)
{
  Canvas canvas(10, 10, kBlack);
  canvas.drawLine({-1e9f, 5.5f}, 1.f, {1e9f, 5.5f}, 1.f, kRed, 1.f, false);
  EXPECT_EQ(countPixels(canvas, kRed), 10);
}

TEST(Canvas, TriangleFillsThePixelCentresInside)
{
  Canvas canvas(10, 10, kBlack);
  // The lower-left half of the 10 x 10 square: centres with x + 0.5 <= y + 0.5.
  canvas.drawTriangle({0.f, 0.f}, 1.f, {10.f, 10.f}, 1.f, {0.f, 10.f}, 1.f, kBlue);
  int expected = 0;
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 10; ++x)
      expected += x <= y;
  EXPECT_EQ(countPixels(canvas, kBlue), expected);
  EXPECT_EQ(canvas.getPixel(0, 9), kBlue);
  EXPECT_EQ(canvas.getPixel(9, 0), kBlack);
}

TEST(Canvas, PngRoundTripsThePixels)
{
  Canvas canvas(16, 12, kBlack);
  canvas.drawSplat({4.5f, 4.5f}, 1.f, 2.f, Colour{10, 200, 30});
  canvas.drawText("A", {8, 10}, 0.3, Colour{255, 255, 255});
  const std::vector<std::uint8_t> png = canvas.encodePng();
  const cv::Mat decoded = cv::imdecode(png, cv::IMREAD_COLOR);
  ASSERT_EQ(decoded.cols, 16);
  ASSERT_EQ(decoded.rows, 12);
  EXPECT_EQ(cv::norm(decoded, canvas.getImage(), cv::NORM_INF), 0.0);
  EXPECT_EQ(png, canvas.encodePng());
}

TEST(Canvas, SavePngIntoAMissingFolderIsAnInputError)
{
  pcl_grasp_test::TempDir dir;
  Canvas canvas(4, 4);
  EXPECT_THROW(canvas.savePng(dir.file("missing/out.png")), pcl_grasp::InputError);
  canvas.savePng(dir.file("out.png"));
  EXPECT_EQ(pcl_grasp_test::readFile(dir.file("out.png")).substr(1, 3), "PNG");
}

TEST(Canvas, FitTextCutsWithAnEllipsis)
{
  const std::string text = "a rather long name of an object file.ply";
  const int width = Canvas::textSize(text, 0.5).x();
  EXPECT_EQ(Canvas::fitText(text, 0.5, width), text);
  const std::string cut = Canvas::fitText(text, 0.5, width / 2);
  EXPECT_LE(Canvas::textSize(cut, 0.5).x(), width / 2);
  EXPECT_EQ(cut.substr(cut.size() - 3), "...");
  EXPECT_EQ(text.rfind(cut.substr(0, cut.size() - 3), 0), 0u);
  const std::string start_cut = Canvas::fitText(text, 0.5, width / 2, 1, true);
  EXPECT_LE(Canvas::textSize(start_cut, 0.5).x(), width / 2);
  EXPECT_EQ(start_cut.substr(0, 3), "...");
  EXPECT_EQ(text.substr(text.size() - (start_cut.size() - 3)), start_cut.substr(3));
}

TEST(Canvas, RejectsBadSizesAndPixels)
{
  EXPECT_THROW(Canvas(0, 10), pcl_grasp::ParameterError);
  EXPECT_THROW(Canvas(10, Canvas::kMaxSize + 1), pcl_grasp::ParameterError);
  Canvas canvas(4, 4);
  EXPECT_THROW(canvas.getPixel(4, 0), pcl_grasp::ParameterError);
}
