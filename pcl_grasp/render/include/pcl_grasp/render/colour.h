#pragma once

#include <algorithm>
#include <cstdint>

namespace pcl_grasp
{
/** An 8-bit sRGB colour. Stored as red, green, blue (the Canvas converts to OpenCV's BGR). */
struct Colour
{
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;

  constexpr Colour() = default;
  constexpr Colour(std::uint8_t red, std::uint8_t green, std::uint8_t blue)
    : r(red), g(green), b(blue)
  {}

  /** Every channel multiplied by factor (clamped to [0, 255], rounded). */
  Colour
  scaled(float factor) const
  {
    const auto channel = [factor](std::uint8_t c) {
      return static_cast<std::uint8_t>(std::clamp(c * factor + 0.5f, 0.f, 255.f));
    };
    return {channel(r), channel(g), channel(b)};
  }

  /** (1 - t) * this + t * other, t in [0, 1]. */
  Colour
  mixed(const Colour& other, float t) const
  {
    const float u = std::clamp(t, 0.f, 1.f);
    const auto channel = [u](std::uint8_t a, std::uint8_t b) {
      return static_cast<std::uint8_t>(std::clamp((1.f - u) * a + u * b + 0.5f, 0.f, 255.f));
    };
    return {channel(r, other.r), channel(g, other.g), channel(b, other.b)};
  }

  friend bool
  operator==(const Colour& a, const Colour& b)
  {
    return a.r == b.r && a.g == b.g && a.b == b.b;
  }
  friend bool
  operator!=(const Colour& a, const Colour& b)
  {
    return !(a == b);
  }
};

/** The colours the figures use for each role (docs/viewer.md lists them). */
namespace palette
{
constexpr Colour kBackground{34, 34, 38};       ///< view panels
constexpr Colour kCaptionBackground{20, 20, 24};
constexpr Colour kText{235, 235, 235};
constexpr Colour kDimText{150, 150, 160};
constexpr Colour kPoint{205, 205, 205};         ///< plain points (grey, shaded by depth)
constexpr Colour kHandle{255, 150, 30};         ///< CylinderHandleEstimation's handle points
constexpr Colour kBucketMaximum{60, 220, 90};   ///< PlateRimGrasp's bucket maxima
constexpr Colour kCylinder{40, 210, 230};       ///< the fitted cylinder's outline
constexpr Colour kGripper{70, 110, 255};        ///< fingers and palm
constexpr Colour kApproach{235, 50, 50};        ///< approach arrow and gripping point
constexpr Colour kContact{230, 70, 230};        ///< contacts and their normals (--check)
constexpr Colour kCamera{250, 220, 60};         ///< the direction the camera saw the object from
constexpr Colour kSuccess{90, 220, 110};
constexpr Colour kFailure{240, 70, 70};
constexpr Colour kMisclassified{230, 20, 20};   ///< the sheet's frame of a wrong tile
constexpr Colour kWhite{255, 255, 255};
constexpr Colour kBlack{0, 0, 0};
}  // namespace palette

}  // namespace pcl_grasp
