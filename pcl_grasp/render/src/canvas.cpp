#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/render/canvas.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>

namespace pcl_grasp
{
namespace
{
/** Larger splats and lines than this are clamped (a figure never needs them, and a bad scale
 * must not make a loop run for hours). */
constexpr float kMaxRadiusPx = 500.f;

cv::Scalar
bgr(const Colour& colour)
{
  return cv::Scalar(colour.b, colour.g, colour.r);
}

/** Clips the parametric segment a + t (b - a), t in [0, 1], to [lo, hi] per axis
 * (Liang-Barsky, in double: far-away ends must not cancel the visible part); false if nothing is
 * left. */
bool
clipSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& lo,
            const Eigen::Vector2d& hi, double& t0, double& t1)
{
  t0 = 0.0;
  t1 = 1.0;
  const Eigen::Vector2d d = b - a;
  for (int axis = 0; axis < 2; ++axis) {
    const double p[2] = {-d[axis], d[axis]};
    const double q[2] = {a[axis] - lo[axis], hi[axis] - a[axis]};
    for (int k = 0; k < 2; ++k) {
      if (p[k] == 0.0) {
        if (q[k] < 0.0)
          return false;
        continue;
      }
      const double t = q[k] / p[k];
      if (p[k] < 0.0)
        t0 = std::max(t0, t);
      else
        t1 = std::min(t1, t);
    }
  }
  return t0 <= t1;
}
}  // namespace

Canvas::Canvas(int width, int height, const Colour& background)
{
  if (width < 1 || height < 1 || width > kMaxSize || height > kMaxSize)
    throw ParameterError(std::string(getClassName()) + ": size " + std::to_string(width) + "x" +
                         std::to_string(height) + " must lie in [1, " +
                         std::to_string(kMaxSize) + "] each");
  colour_.create(height, width, CV_8UC3);
  depth_.create(height, width, CV_32FC1);
  clear(background);
}

void
Canvas::clear(const Colour& background)
{
  colour_.setTo(bgr(background));
  depth_.setTo(cv::Scalar(std::numeric_limits<float>::infinity()));
}

Colour
Canvas::getPixel(int x, int y) const
{
  if (!contains(x, y))
    throw ParameterError(std::string(getClassName()) + ": pixel (" + std::to_string(x) + ", " +
                         std::to_string(y) + ") lies outside the image");
  const cv::Vec3b& p = colour_.at<cv::Vec3b>(y, x);
  return {p[2], p[1], p[0]};
}

float
Canvas::getDepth(int x, int y) const
{
  if (!contains(x, y))
    throw ParameterError(std::string(getClassName()) + ": pixel (" + std::to_string(x) + ", " +
                         std::to_string(y) + ") lies outside the image");
  return depth_.at<float>(y, x);
}

void
Canvas::setPixel(int x, int y, const Colour& colour)
{
  if (contains(x, y))
    colour_.at<cv::Vec3b>(y, x) = cv::Vec3b(colour.b, colour.g, colour.r);
}

bool
Canvas::setPixelDepthTested(int x, int y, float depth, const Colour& colour)
{
  if (!contains(x, y) || !(depth < depth_.at<float>(y, x)))
    return false;
  depth_.at<float>(y, x) = depth;
  colour_.at<cv::Vec3b>(y, x) = cv::Vec3b(colour.b, colour.g, colour.r);
  return true;
}

void
Canvas::drawSplat(const Eigen::Vector2f& centre, float depth, float radius_px,
                  const Colour& colour)
{
  if (!centre.allFinite() || std::isnan(depth) || std::isnan(radius_px))
    return;
  const float r = std::clamp(radius_px, 0.f, kMaxRadiusPx);
  const float w = static_cast<float>(getWidth()), h = static_cast<float>(getHeight());
  if (centre.x() < -r - 1.f || centre.y() < -r - 1.f || centre.x() > w + r + 1.f ||
      centre.y() > h + r + 1.f)
    return;
  const int cx = static_cast<int>(std::floor(centre.x()));
  const int cy = static_cast<int>(std::floor(centre.y()));
  setPixelDepthTested(cx, cy, depth, colour);
  const int x0 = std::max(0, static_cast<int>(std::floor(centre.x() - r)));
  const int x1 = std::min(getWidth() - 1, static_cast<int>(std::floor(centre.x() + r)));
  const int y0 = std::max(0, static_cast<int>(std::floor(centre.y() - r)));
  const int y1 = std::min(getHeight() - 1, static_cast<int>(std::floor(centre.y() + r)));
  const float r2 = r * r;
  for (int y = y0; y <= y1; ++y) {
    const float dy = static_cast<float>(y) + 0.5f - centre.y();
    for (int x = x0; x <= x1; ++x) {
      const float dx = static_cast<float>(x) + 0.5f - centre.x();
      if (dx * dx + dy * dy <= r2 && !(x == cx && y == cy))
        setPixelDepthTested(x, y, depth, colour);
    }
  }
}

void
Canvas::drawDisc(const Eigen::Vector2f& centre, float radius_px, const Colour& colour)
{
  if (!centre.allFinite() || std::isnan(radius_px))
    return;
  const float r = std::clamp(radius_px, 0.f, kMaxRadiusPx);
  setPixel(static_cast<int>(std::floor(centre.x())), static_cast<int>(std::floor(centre.y())),
           colour);
  if (centre.x() < -r - 1.f || centre.y() < -r - 1.f ||
      centre.x() > static_cast<float>(getWidth()) + r + 1.f ||
      centre.y() > static_cast<float>(getHeight()) + r + 1.f)
    return;
  const int x0 = std::max(0, static_cast<int>(std::floor(centre.x() - r)));
  const int x1 = std::min(getWidth() - 1, static_cast<int>(std::floor(centre.x() + r)));
  const int y0 = std::max(0, static_cast<int>(std::floor(centre.y() - r)));
  const int y1 = std::min(getHeight() - 1, static_cast<int>(std::floor(centre.y() + r)));
  for (int y = y0; y <= y1; ++y) {
    const float dy = static_cast<float>(y) + 0.5f - centre.y();
    for (int x = x0; x <= x1; ++x) {
      const float dx = static_cast<float>(x) + 0.5f - centre.x();
      if (dx * dx + dy * dy <= r * r)
        setPixel(x, y, colour);
    }
  }
}

void
Canvas::drawLine(const Eigen::Vector2f& a, float depth_a, const Eigen::Vector2f& b, float depth_b,
                 const Colour& colour, float thickness_px, bool depth_test)
{
  if (!a.allFinite() || !b.allFinite() || std::isnan(depth_a) || std::isnan(depth_b) ||
      std::isnan(thickness_px))
    return;
  const float r = 0.5f * std::clamp(thickness_px, 1.f, 2.f * kMaxRadiusPx);
  const Eigen::Vector2d margin(r + 1.0, r + 1.0);
  const Eigen::Vector2d size(getWidth(), getHeight());
  const Eigen::Vector2d ad = a.cast<double>(), bd = b.cast<double>();
  double t0 = 0.0, t1 = 1.0;
  if (!clipSegment(ad, bd, -margin, size + margin, t0, t1))
    return;
  const Eigen::Vector2f start = (ad + t0 * (bd - ad)).cast<float>();
  const Eigen::Vector2f end = (ad + t1 * (bd - ad)).cast<float>();
  const float d0 = static_cast<float>(depth_a + t0 * (static_cast<double>(depth_b) - depth_a));
  const float d1 = static_cast<float>(depth_a + t1 * (static_cast<double>(depth_b) - depth_a));
  // Half-pixel steps: consecutive stamps overlap, so the line has no gaps at any slope.
  const int steps = static_cast<int>(std::ceil(2.f * (end - start).norm())) + 1;
  for (int i = 0; i <= steps; ++i) {
    const float t = static_cast<float>(i) / static_cast<float>(steps);
    const Eigen::Vector2f p = start + t * (end - start);
    const float depth = d0 + t * (d1 - d0);
    if (r <= 0.5f) {
      const int x = static_cast<int>(std::floor(p.x())), y = static_cast<int>(std::floor(p.y()));
      if (depth_test)
        setPixelDepthTested(x, y, depth, colour);
      else
        setPixel(x, y, colour);
      continue;
    }
    const int x0 = std::max(0, static_cast<int>(std::floor(p.x() - r)));
    const int x1 = std::min(getWidth() - 1, static_cast<int>(std::floor(p.x() + r)));
    const int y0 = std::max(0, static_cast<int>(std::floor(p.y() - r)));
    const int y1 = std::min(getHeight() - 1, static_cast<int>(std::floor(p.y() + r)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const float dx = static_cast<float>(x) + 0.5f - p.x();
        const float dy = static_cast<float>(y) + 0.5f - p.y();
        if (dx * dx + dy * dy > r * r)
          continue;
        if (depth_test)
          setPixelDepthTested(x, y, depth, colour);
        else
          setPixel(x, y, colour);
      }
  }
}

void
Canvas::drawTriangle(const Eigen::Vector2f& p0, float depth0, const Eigen::Vector2f& p1,
                     float depth1, const Eigen::Vector2f& p2, float depth2, const Colour& colour)
{
  if (!p0.allFinite() || !p1.allFinite() || !p2.allFinite() || std::isnan(depth0) ||
      std::isnan(depth1) || std::isnan(depth2))
    return;
  const auto edge = [](const Eigen::Vector2f& a, const Eigen::Vector2f& b,
                       const Eigen::Vector2f& p) {
    return (b.x() - a.x()) * (p.y() - a.y()) - (b.y() - a.y()) * (p.x() - a.x());
  };
  const float area = edge(p0, p1, p2);
  if (!(std::abs(area) > 1e-8f))
    return;
  const float lo_x = std::min({p0.x(), p1.x(), p2.x()}), hi_x = std::max({p0.x(), p1.x(), p2.x()});
  const float lo_y = std::min({p0.y(), p1.y(), p2.y()}), hi_y = std::max({p0.y(), p1.y(), p2.y()});
  const int x0 = static_cast<int>(std::max(0.f, std::floor(lo_x - 0.5f)));
  const int y0 = static_cast<int>(std::max(0.f, std::floor(lo_y - 0.5f)));
  const int x1 = static_cast<int>(std::min(static_cast<float>(getWidth() - 1), std::ceil(hi_x)));
  const int y1 = static_cast<int>(std::min(static_cast<float>(getHeight() - 1), std::ceil(hi_y)));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const Eigen::Vector2f p(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
      const float w0 = edge(p1, p2, p) / area;
      const float w1 = edge(p2, p0, p) / area;
      const float w2 = edge(p0, p1, p) / area;
      if (w0 < 0.f || w1 < 0.f || w2 < 0.f)
        continue;
      setPixelDepthTested(x, y, w0 * depth0 + w1 * depth1 + w2 * depth2, colour);
    }
}

void
Canvas::drawRectangle(int x, int y, int width, int height, const Colour& colour, int thickness_px)
{
  if (width <= 0 || height <= 0 || thickness_px <= 0)
    return;
  const int t = std::min({thickness_px, (width + 1) / 2, (height + 1) / 2});
  fillRectangle(x, y, width, t, colour);
  fillRectangle(x, y + height - t, width, t, colour);
  fillRectangle(x, y, t, height, colour);
  fillRectangle(x + width - t, y, t, height, colour);
}

void
Canvas::fillRectangle(int x, int y, int width, int height, const Colour& colour)
{
  const cv::Rect rect = cv::Rect(x, y, std::max(width, 0), std::max(height, 0)) &
                        cv::Rect(0, 0, getWidth(), getHeight());
  if (rect.area() > 0)
    colour_(rect).setTo(bgr(colour));
}

void
Canvas::drawText(const std::string& text, const Eigen::Vector2i& origin, double scale,
                 const Colour& colour, int thickness)
{
  if (text.empty() || !(scale > 0.0) || thickness < 1)
    return;
  cv::putText(colour_, text, cv::Point(origin.x(), origin.y()), cv::FONT_HERSHEY_SIMPLEX, scale,
              bgr(colour), thickness, cv::LINE_AA);
}

Eigen::Vector2i
Canvas::textSize(const std::string& text, double scale, int thickness)
{
  if (text.empty() || !(scale > 0.0))
    return Eigen::Vector2i::Zero();
  int baseline = 0;
  const cv::Size size =
      cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, std::max(thickness, 1), &baseline);
  return {size.width, size.height};
}

std::string
Canvas::fitText(const std::string& text, double scale, int max_width_px, int thickness,
                bool keep_end)
{
  if (textSize(text, scale, thickness).x() <= max_width_px)
    return text;
  const auto cut = [&](std::size_t kept) {
    return keep_end ? "..." + text.substr(text.size() - kept) : text.substr(0, kept) + "...";
  };
  // The most characters that fit with the ellipsis (widths grow with the length).
  std::size_t lo = 0, hi = text.size();
  while (lo < hi) {
    const std::size_t mid = (lo + hi + 1) / 2;
    if (textSize(cut(mid), scale, thickness).x() <= max_width_px)
      lo = mid;
    else
      hi = mid - 1;
  }
  return cut(lo);
}

void
Canvas::drawCanvas(const Canvas& other, int x, int y)
{
  const cv::Rect target = cv::Rect(x, y, other.getWidth(), other.getHeight()) &
                          cv::Rect(0, 0, getWidth(), getHeight());
  if (target.area() <= 0)
    return;
  const cv::Rect source(target.x - x, target.y - y, target.width, target.height);
  other.colour_(source).copyTo(colour_(target));
}

std::vector<std::uint8_t>
Canvas::encodePng() const
{
  std::vector<std::uint8_t> bytes;
  if (!cv::imencode(".png", colour_, bytes, {cv::IMWRITE_PNG_COMPRESSION, 6}))
    throw InputError(std::string(getClassName()) + ": PNG encoding failed");
  return bytes;
}

void
Canvas::savePng(const std::string& path) const
{
  const std::vector<std::uint8_t> bytes = encodePng();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (out)
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
  if (!out)
    throw InputError(path + ": cannot write the image (missing folder or no permission?)");
}

}  // namespace pcl_grasp
