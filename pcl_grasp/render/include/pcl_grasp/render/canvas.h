#pragma once

#include <pcl_grasp/render/colour.h>

#include <Eigen/Core>

#include <opencv2/core.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace pcl_grasp
{
/** A z-buffered RGB image the figures are drawn on, without a display (OpenCV only).
 *
 * Pixel (x, y) covers [x, x + 1) x [y, y + 1), x to the right, y down; a shape covers the pixels
 * whose centre (x + 0.5, y + 0.5) it contains. Depth-tested primitives draw a pixel only where
 * their depth is smaller (nearer) than the one stored, and store theirs; the others (depth_test
 * false, text, rectangles) paint over and leave the depth alone. Everything is deterministic:
 * the same calls give the same pixels (no time, randomness or threads), and anything outside the
 * image is clipped.
 *
 * \code
 * pcl_grasp::Canvas canvas(320, 240, pcl_grasp::palette::kBackground);
 * canvas.drawSplat({160.5f, 120.5f}, 1.0f, 3.f, pcl_grasp::palette::kPoint);
 * canvas.drawText("mug", {4, 16}, 0.5, pcl_grasp::palette::kText);
 * canvas.savePng("out.png");
 * \endcode */
class Canvas
{
public:
  using Ptr = std::shared_ptr<Canvas>;
  using ConstPtr = std::shared_ptr<const Canvas>;

  /** Largest width or height, pixels. */
  static constexpr int kMaxSize = 20000;

  /** Throws ParameterError for a size outside [1, kMaxSize]. */
  Canvas(int width, int height, const Colour& background = palette::kBackground);

  int
  getWidth() const
  {
    return colour_.cols;
  }
  int
  getHeight() const
  {
    return colour_.rows;
  }

  /** Every pixel to background, every depth to +infinity. */
  void
  clear(const Colour& background);

  bool
  contains(int x, int y) const
  {
    return x >= 0 && y >= 0 && x < colour_.cols && y < colour_.rows;
  }
  /** The colour of a pixel; ParameterError outside the image. */
  Colour
  getPixel(int x, int y) const;
  /** The stored depth (+infinity where nothing depth-tested was drawn); ParameterError outside. */
  float
  getDepth(int x, int y) const;

  /** Paints one pixel if it lies inside (no depth). */
  void
  setPixel(int x, int y, const Colour& colour);
  /** Paints one pixel if it lies inside and depth is nearer than the stored one, and stores it.
   * Returns whether it painted. */
  bool
  setPixelDepthTested(int x, int y, float depth, const Colour& colour);

  /** A filled disc of radius_px around centre, depth-tested at depth. A radius below 0.5 still
   * paints the pixel holding the centre (so a point is never lost). */
  void
  drawSplat(const Eigen::Vector2f& centre, float depth, float radius_px, const Colour& colour);

  /** A filled disc like drawSplat, painted over everything (no depth test or write). */
  void
  drawDisc(const Eigen::Vector2f& centre, float radius_px, const Colour& colour);

  /** A segment of thickness_px (a disc swept along it; at least one pixel wide), its depth
   * interpolated linearly from depth_a to depth_b. */
  void
  drawLine(const Eigen::Vector2f& a, float depth_a, const Eigen::Vector2f& b, float depth_b,
           const Colour& colour, float thickness_px = 1.f, bool depth_test = true);

  /** A filled triangle, depth interpolated linearly across it, always depth-tested. */
  void
  drawTriangle(const Eigen::Vector2f& p0, float depth0, const Eigen::Vector2f& p1, float depth1,
               const Eigen::Vector2f& p2, float depth2, const Colour& colour);

  /** Rectangle outline of thickness_px pixels inside [x, x + width) x [y, y + height). */
  void
  drawRectangle(int x, int y, int width, int height, const Colour& colour, int thickness_px = 1);
  void
  fillRectangle(int x, int y, int width, int height, const Colour& colour);

  /** Text with OpenCV's Hershey simplex font (deterministic, no font files); origin is the left
   * end of the baseline. */
  void
  drawText(const std::string& text, const Eigen::Vector2i& origin, double scale,
           const Colour& colour, int thickness = 1);
  /** Width and height (above the baseline) of the text drawn at that scale, pixels. */
  static Eigen::Vector2i
  textSize(const std::string& text, double scale, int thickness = 1);
  /** The text, cut with "..." so that it is at most max_width_px wide: its end is cut, or with
   * keep_end its start (for paths, whose file name matters most). */
  static std::string
  fitText(const std::string& text, double scale, int max_width_px, int thickness = 1,
          bool keep_end = false);

  /** Copies another canvas's colours (not its depths) with its top left corner at (x, y). */
  void
  drawCanvas(const Canvas& other, int x, int y);

  /** The colours, CV_8UC3 in OpenCV's BGR order. */
  const cv::Mat&
  getImage() const
  {
    return colour_;
  }

  /** The image as PNG bytes (compression level 6; deterministic). */
  std::vector<std::uint8_t>
  encodePng() const;
  /** Writes encodePng() to path; InputError "<path>: cannot write ..." on failure. */
  void
  savePng(const std::string& path) const;

  static const char*
  getClassName()
  {
    return "Canvas";
  }

private:
  cv::Mat colour_;  // CV_8UC3, BGR
  cv::Mat depth_;   // CV_32FC1
};

}  // namespace pcl_grasp
