#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/render/camera.h>

#include <Eigen/Geometry>

#include <cmath>
#include <string>

namespace pcl_grasp
{
namespace
{
constexpr int kMaxSize = 100000;

std::string
prefix()
{
  return std::string(Camera::getClassName()) + ": ";
}
}  // namespace

Camera
Camera::lookAt(const Eigen::Vector3f& eye, const Eigen::Vector3f& target,
               const Eigen::Vector3f& up, int width, int height)
{
  if (!eye.allFinite() || !target.allFinite() || !up.allFinite())
    throw ParameterError(prefix() + "eye, target and up must be finite");
  if (width < 1 || width > kMaxSize || height < 1 || height > kMaxSize)
    throw ParameterError(prefix() + "image size " + std::to_string(width) + "x" +
                         std::to_string(height) + " must lie in [1, " +
                         std::to_string(kMaxSize) + "] each");
  const Eigen::Vector3f forward = target - eye;
  if (!(forward.norm() > 0.f))
    throw ParameterError(prefix() + "eye and target coincide");
  Camera camera;
  camera.eye_ = eye;
  camera.forward_ = forward.normalized();
  const Eigen::Vector3f right = camera.forward_.cross(up);
  if (!(right.norm() > 1e-6f * std::max(1.f, up.norm())))
    throw ParameterError(prefix() + "up is zero or parallel to the viewing direction");
  camera.right_ = right.normalized();
  camera.up_ = camera.right_.cross(camera.forward_);
  camera.width_ = width;
  camera.height_ = height;
  return camera;
}

Camera
Camera::orthographic(const Eigen::Vector3f& eye, const Eigen::Vector3f& target,
                     const Eigen::Vector3f& up, int width, int height, float metres_per_pixel)
{
  if (!(std::isfinite(metres_per_pixel) && metres_per_pixel > 0.f))
    throw ParameterError(prefix() + "metres_per_pixel must be finite and > 0");
  Camera camera = lookAt(eye, target, up, width, height);
  camera.projection_ = Projection::orthographic;
  camera.metres_per_pixel_ = metres_per_pixel;
  return camera;
}

Camera
Camera::perspective(const Eigen::Vector3f& eye, const Eigen::Vector3f& target,
                    const Eigen::Vector3f& up, int width, int height, float vertical_fov_rad)
{
  if (!(vertical_fov_rad > 0.f && vertical_fov_rad < static_cast<float>(M_PI)))
    throw ParameterError(prefix() + "vertical_fov_rad must lie in (0, pi)");
  Camera camera = lookAt(eye, target, up, width, height);
  camera.projection_ = Projection::perspective;
  camera.focal_px_ = 0.5f * static_cast<float>(height) / std::tan(0.5f * vertical_fov_rad);
  return camera;
}

Eigen::Vector3f
Camera::toView(const Eigen::Vector3f& point) const
{
  const Eigen::Vector3f d = point - eye_;
  return {d.dot(right_), d.dot(up_), d.dot(forward_)};
}

bool
Camera::projectView(const Eigen::Vector3f& view_point, Eigen::Vector2f& pixel) const
{
  if (!view_point.allFinite())
    return false;
  const float cx = 0.5f * static_cast<float>(width_);
  const float cy = 0.5f * static_cast<float>(height_);
  if (projection_ == Projection::orthographic) {
    pixel = {cx + view_point.x() / metres_per_pixel_, cy - view_point.y() / metres_per_pixel_};
    return true;
  }
  if (!(view_point.z() > kNearDepth))
    return false;
  pixel = {cx + focal_px_ * view_point.x() / view_point.z(),
           cy - focal_px_ * view_point.y() / view_point.z()};
  return true;
}

bool
Camera::project(const Eigen::Vector3f& point, Eigen::Vector2f& pixel, float& depth) const
{
  const Eigen::Vector3f view = toView(point);
  if (!projectView(view, pixel))
    return false;
  depth = view.z();
  return true;
}

Eigen::Vector3f
Camera::rayDirection(const Eigen::Vector3f& point) const
{
  if (projection_ == Projection::orthographic)
    return forward_;
  const Eigen::Vector3f d = point - eye_;
  return d.norm() > 0.f ? Eigen::Vector3f(d.normalized()) : forward_;
}

float
Camera::metresPerPixelAt(float depth) const
{
  if (projection_ == Projection::orthographic)
    return metres_per_pixel_;
  return std::max(depth, kNearDepth) / focal_px_;
}

}  // namespace pcl_grasp
