#pragma once

#include <Eigen/Core>

#include <memory>

namespace pcl_grasp
{
/** A look-at camera for the headless renderer: orthographic or perspective, over an image of
 * width x height pixels.
 *
 * View coordinates: x to the image's right, y to the image's top, z forward (the depth, growing
 * away from the eye). Image coordinates are continuous: pixel (i, j) covers [i, i + 1) x
 * [j, j + 1), x to the right and y down, so the point the camera looks at lands at
 * (width / 2, height / 2), in pixel (width / 2, height / 2) rounded down.
 * - orthographic: u = width / 2 + x / metres_per_pixel, v = height / 2 - y / metres_per_pixel;
 *   every depth is visible.
 * - perspective: u = width / 2 + f x / z, v = height / 2 - f y / z, with f = (height / 2) /
 *   tan(vertical_fov / 2); only depths beyond kNearDepth are visible.
 *
 * \code
 * const auto front = pcl_grasp::Camera::orthographic({0, -1, 0}, {0, 0, 0}, {0, 0, 1}, 400, 300,
 *                                                     0.001f);  // looking along +Y, 1 mm/px
 * Eigen::Vector2f pixel;
 * float depth;
 * if (front.project({0.01f, 0, 0.02f}, pixel, depth)) ...  // pixel (210, 130), depth 1
 * \endcode */
class Camera
{
public:
  using Ptr = std::shared_ptr<Camera>;
  using ConstPtr = std::shared_ptr<const Camera>;

  enum class Projection
  {
    orthographic,
    perspective
  };

  /** Nearest depth a perspective camera shows, m. */
  static constexpr float kNearDepth = 1e-3f;

  /** Throws ParameterError for a non-finite or coincident eye and target, an up parallel to the
   * viewing direction, a size outside [1, 100000] or a metres_per_pixel that is not finite and
   * > 0. */
  static Camera
  orthographic(const Eigen::Vector3f& eye, const Eigen::Vector3f& target,
               const Eigen::Vector3f& up, int width, int height, float metres_per_pixel);

  /** As orthographic; vertical_fov_rad must lie in (0, pi). */
  static Camera
  perspective(const Eigen::Vector3f& eye, const Eigen::Vector3f& target,
              const Eigen::Vector3f& up, int width, int height, float vertical_fov_rad);

  /** The point in view coordinates (x right, y up, z forward). */
  Eigen::Vector3f
  toView(const Eigen::Vector3f& point) const;

  /** Image position of a point given in view coordinates; false if it is not visible (not finite,
   * or nearer than kNearDepth for a perspective camera). */
  bool
  projectView(const Eigen::Vector3f& view_point, Eigen::Vector2f& pixel) const;

  /** Image position and depth (view z) of a world point; false as projectView. */
  bool
  project(const Eigen::Vector3f& point, Eigen::Vector2f& pixel, float& depth) const;

  /** Unit direction from the eye towards the point (the viewing direction for an orthographic
   * camera). */
  Eigen::Vector3f
  rayDirection(const Eigen::Vector3f& point) const;

  /** Length in metres of one pixel at that depth (at any depth for an orthographic camera). */
  float
  metresPerPixelAt(float depth) const;

  Projection
  getProjection() const
  {
    return projection_;
  }
  int
  getWidth() const
  {
    return width_;
  }
  int
  getHeight() const
  {
    return height_;
  }
  const Eigen::Vector3f&
  getEye() const
  {
    return eye_;
  }
  /** Unit viewing direction (view +z). */
  const Eigen::Vector3f&
  getForward() const
  {
    return forward_;
  }
  /** Unit direction of the image's right (view +x). */
  const Eigen::Vector3f&
  getRight() const
  {
    return right_;
  }
  /** Unit direction of the image's top (view +y), the given up made orthogonal to forward. */
  const Eigen::Vector3f&
  getUp() const
  {
    return up_;
  }
  /** Orthographic only. */
  float
  getMetresPerPixel() const
  {
    return metres_per_pixel_;
  }
  /** Perspective only: f in pixels. */
  float
  getFocalLengthPixels() const
  {
    return focal_px_;
  }

  static const char*
  getClassName()
  {
    return "Camera";
  }

private:
  Camera() = default;
  static Camera
  lookAt(const Eigen::Vector3f& eye, const Eigen::Vector3f& target, const Eigen::Vector3f& up,
         int width, int height);

  Projection projection_ = Projection::orthographic;
  int width_ = 1;
  int height_ = 1;
  Eigen::Vector3f eye_ = Eigen::Vector3f::Zero();
  Eigen::Vector3f forward_ = Eigen::Vector3f::UnitZ();
  Eigen::Vector3f right_ = Eigen::Vector3f::UnitX();
  Eigen::Vector3f up_ = Eigen::Vector3f::UnitY();
  float metres_per_pixel_ = 1.f;
  float focal_px_ = 1.f;
};

}  // namespace pcl_grasp
