#include <pcl_grasp/filters/impl/virtual_scanner.hpp>

#include <pcl/point_types.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <string>

namespace pcl_grasp
{
namespace
{
constexpr int kMaxImageSide = 8192;
// Geometry closer than this to the camera plane is ignored; it keeps the projection of triangles
// that cross the camera plane finite. Anything between it and min_depth_m still occludes.
constexpr double kNearPlaneM = 1e-3;

bool
isFinite(const Eigen::Vector3f& v)
{
  return v.allFinite();
}

std::string
formatValue(double value)
{
  std::ostringstream ss;
  ss << value;
  return ss.str();
}

/** Camera-to-world rotation of the optical frame (x right, y down, z forward); columns are the
 * camera axes in the world. Assumes validated parameters. */
Eigen::Matrix3d
lookAtRotation(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up)
{
  const Eigen::Vector3d forward = (target - eye).normalized();
  const Eigen::Vector3d right = forward.cross(up).normalized();
  const Eigen::Vector3d down = forward.cross(right);
  Eigen::Matrix3d rotation;
  rotation.col(0) = right;
  rotation.col(1) = down;
  rotation.col(2) = forward;
  return rotation;
}
}  // namespace

void
VirtualScanner::lookAtSpherical(Parameters& parameters, const Eigen::Vector3f& target,
                                float azimuth_rad, float elevation_rad, float distance_m)
{
  const std::string who = getClassName();
  if (!(distance_m > 0.f) || !std::isfinite(distance_m))
    throw ParameterError(who + ": lookAtSpherical distance_m must be a positive finite number " +
                         "(got " + formatValue(distance_m) + ")");
  if (!std::isfinite(azimuth_rad) || !std::isfinite(elevation_rad))
    throw ParameterError(who + ": lookAtSpherical azimuth_rad and elevation_rad must be finite");
  if (!isFinite(target))
    throw ParameterError(who + ": lookAtSpherical target must be finite");
  const double ca = std::cos(azimuth_rad), sa = std::sin(azimuth_rad);
  const double ce = std::cos(elevation_rad), se = std::sin(elevation_rad);
  const Eigen::Vector3d horizontal(ca, sa, 0.0);
  const Eigen::Vector3d offset = distance_m * (ce * horizontal + se * Eigen::Vector3d::UnitZ());
  // World +Z projected onto the image plane; unlike +Z itself it never becomes parallel to the
  // view direction, so top and bottom views are defined and continuous with the others.
  const Eigen::Vector3d up = ce * Eigen::Vector3d::UnitZ() - se * horizontal;
  parameters.target = target;
  parameters.eye = (target.cast<double>() + offset).cast<float>();
  parameters.up = up.cast<float>();
}

void
VirtualScanner::validateParameters() const
{
  const std::string who = getClassName();
  const CameraIntrinsics& in = parameters_.intrinsics;
  auto require = [&who](bool ok, const std::string& field, const std::string& rule, double value) {
    if (!ok)
      throw ParameterError(who + ": " + field + " " + rule + " (got " + formatValue(value) + ")");
  };
  require(in.width >= 1 && in.width <= kMaxImageSide, "intrinsics.width", "must be in [1, 8192]",
          in.width);
  require(in.height >= 1 && in.height <= kMaxImageSide, "intrinsics.height",
          "must be in [1, 8192]", in.height);
  require(in.fx > 0.f && std::isfinite(in.fx), "intrinsics.fx", "must be a positive finite number",
          in.fx);
  require(in.fy > 0.f && std::isfinite(in.fy), "intrinsics.fy", "must be a positive finite number",
          in.fy);
  require(std::isfinite(in.cx), "intrinsics.cx", "must be finite", in.cx);
  require(std::isfinite(in.cy), "intrinsics.cy", "must be finite", in.cy);
  if (!isFinite(parameters_.eye))
    throw ParameterError(who + ": eye must be finite");
  if (!isFinite(parameters_.target))
    throw ParameterError(who + ": target must be finite");
  if (!isFinite(parameters_.up))
    throw ParameterError(who + ": up must be finite");
  const Eigen::Vector3d view = (parameters_.target - parameters_.eye).cast<double>();
  if (!(view.norm() > 0.0))
    throw ParameterError(who + ": eye and target must differ");
  const Eigen::Vector3d up = parameters_.up.cast<double>();
  if (!(up.norm() > 0.0))
    throw ParameterError(who + ": up must be non-zero");
  if (view.normalized().cross(up.normalized()).norm() < 1e-6)
    throw ParameterError(who + ": up must not be parallel to the view direction (target - eye)");
  require(parameters_.min_depth_m >= 0.f && std::isfinite(parameters_.min_depth_m), "min_depth_m",
          "must be a finite number >= 0", parameters_.min_depth_m);
  require(parameters_.noise_scale >= 0.f && std::isfinite(parameters_.noise_scale), "noise_scale",
          "must be a finite number >= 0", parameters_.noise_scale);
  require(parameters_.max_incidence_deg > 0.f && parameters_.max_incidence_deg <= 90.f,
          "max_incidence_deg", "must be in (0, 90]", parameters_.max_incidence_deg);
  require(parameters_.edge_shadow_px >= 0 && parameters_.edge_shadow_px <= 16, "edge_shadow_px",
          "must be in [0, 16]", parameters_.edge_shadow_px);
  require(parameters_.edge_jump_m > 0.f && std::isfinite(parameters_.edge_jump_m), "edge_jump_m",
          "must be a positive finite number", parameters_.edge_jump_m);
  require(std::isfinite(parameters_.max_depth_m), "max_depth_m", "must be finite",
          parameters_.max_depth_m);
  if (!(parameters_.min_depth_m < parameters_.max_depth_m))
    throw ParameterError(who + ": min_depth_m (" + formatValue(parameters_.min_depth_m) +
                         ") must be less than max_depth_m (" +
                         formatValue(parameters_.max_depth_m) + ")");
}

Eigen::Affine3f
VirtualScanner::getCameraPose() const
{
  validateParameters();
  Eigen::Affine3f pose = Eigen::Affine3f::Identity();
  pose.linear() = lookAtRotation(parameters_.eye.cast<double>(), parameters_.target.cast<double>(),
                                 parameters_.up.cast<double>())
                      .cast<float>();
  pose.translation() = parameters_.eye;
  return pose;
}

void
VirtualScanner::renderAndMeasure()
{
  const std::string who = getClassName();
  if (!mesh_)
    throw InputError(who + ": no input mesh set");
  if (mesh_->triangles.empty())
    throw InputError(who + ": the mesh has no triangles");
  const int n_vertices = static_cast<int>(std::min<std::size_t>(
      mesh_->vertices.size(), static_cast<std::size_t>(std::numeric_limits<int>::max())));
  for (std::size_t i = 0; i < mesh_->triangles.size(); ++i) {
    const Eigen::Vector3i& t = mesh_->triangles[i];
    if (t.minCoeff() < 0 || t.maxCoeff() >= n_vertices)
      throw InputError(who + ": triangle " + std::to_string(i) + " indexes past the " +
                       std::to_string(mesh_->vertices.size()) + " vertices");
  }
  validateParameters();
  camera_origin_ = parameters_.eye.cast<double>();
  camera_rotation_ = lookAtRotation(camera_origin_, parameters_.target.cast<double>(),
                                    parameters_.up.cast<double>());
  render();
  measure();
}

void
VirtualScanner::render()
{
  const CameraIntrinsics& in = parameters_.intrinsics;
  const int width = in.width, height = in.height;
  const std::size_t n_pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  const double fx = in.fx, fy = in.fy, cx = in.cx, cy = in.cy;
  const double far_m = parameters_.max_depth_m;

  std::vector<double> z_buffer(n_pixels, std::numeric_limits<double>::infinity());
  triangle_image_.assign(n_pixels, -1);

  // Pixel ray directions (x/z, y/z, 1) in the camera frame: the hit parameter t is the depth.
  std::vector<double> ray_x(width), ray_y(height);
  for (int u = 0; u < width; ++u)
    ray_x[u] = (u - cx) / fx;
  for (int v = 0; v < height; ++v)
    ray_y[v] = (v - cy) / fy;

  const Eigen::Matrix3d world_to_camera = camera_rotation_.transpose();
  std::vector<Eigen::Vector3d> vertices(mesh_->vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i)
    vertices[i] = world_to_camera * (mesh_->vertices[i].cast<double>() - camera_origin_);

  std::array<Eigen::Vector3d, 4> polygon;
  for (std::size_t tri = 0; tri < mesh_->triangles.size(); ++tri) {
    const Eigen::Vector3i& idx = mesh_->triangles[tri];
    const std::array<Eigen::Vector3d, 3> corner = {vertices[idx[0]], vertices[idx[1]],
                                                   vertices[idx[2]]};
    if (!corner[0].allFinite() || !corner[1].allFinite() || !corner[2].allFinite())
      continue;
    const double z_min = std::min({corner[0].z(), corner[1].z(), corner[2].z()});
    const double z_max = std::max({corner[0].z(), corner[1].z(), corner[2].z()});
    // Entirely behind the near plane, or beyond the far limit (where it could only hide what is
    // out of range anyway).
    if (z_max <= kNearPlaneM || z_min > far_m)
      continue;

    // Pixel bounds from the part of the triangle in front of the near plane: a triangle that
    // crosses it is clipped for the bounds only; the per-pixel test below uses the whole
    // triangle and keeps hits beyond the near plane, which is exact.
    int n_polygon = 0;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& p = corner[k];
      const Eigen::Vector3d& q = corner[(k + 1) % 3];
      const bool p_in = p.z() >= kNearPlaneM, q_in = q.z() >= kNearPlaneM;
      if (p_in)
        polygon[n_polygon++] = p;
      if (p_in != q_in && n_polygon < 4)
        polygon[n_polygon++] = p + (kNearPlaneM - p.z()) / (q.z() - p.z()) * (q - p);
    }
    double u_lo = std::numeric_limits<double>::infinity(), u_hi = -u_lo;
    double v_lo = u_lo, v_hi = -u_lo;
    for (int k = 0; k < n_polygon; ++k) {
      const double z = std::max(polygon[k].z(), kNearPlaneM);
      const double u = fx * polygon[k].x() / z + cx, v = fy * polygon[k].y() / z + cy;
      u_lo = std::min(u_lo, u);
      u_hi = std::max(u_hi, u);
      v_lo = std::min(v_lo, v);
      v_hi = std::max(v_hi, v);
    }
    // A small margin keeps pixel centres on the border inside the box despite rounding.
    constexpr double margin = 1e-6;
    u_lo = std::max(std::ceil(u_lo - margin), 0.0);
    u_hi = std::min(std::floor(u_hi + margin), width - 1.0);
    v_lo = std::max(std::ceil(v_lo - margin), 0.0);
    v_hi = std::min(std::floor(v_hi + margin), height - 1.0);
    if (!(u_lo <= u_hi) || !(v_lo <= v_hi))
      continue;

    const Eigen::Vector3d& a = corner[0];
    const Eigen::Vector3d& b = corner[1];
    const Eigen::Vector3d& c = corner[2];
    // The line through the eye along d meets the triangle iff d is on the same side of the three
    // planes through the eye and an edge (any winding); the shared-edge terms of two neighbours
    // are exact negations, so no pixel falls through the crack between them.
    const Eigen::Vector3d e0 = a.cross(b), e1 = b.cross(c), e2 = c.cross(a);
    const Eigen::Vector3d normal = (b - a).cross(c - a);
    const double plane = normal.dot(a);
    if (plane == 0.0)  // seen edge-on
      continue;
    const int u_begin = static_cast<int>(u_lo), u_end = static_cast<int>(u_hi);
    const int v_begin = static_cast<int>(v_lo), v_end = static_cast<int>(v_hi);
    const int tri_id = static_cast<int>(tri);
    for (int v = v_begin; v <= v_end; ++v) {
      const double y = ray_y[v];
      const double s0_row = e0.y() * y + e0.z(), s1_row = e1.y() * y + e1.z();
      const double s2_row = e2.y() * y + e2.z(), n_row = normal.y() * y + normal.z();
      double* z_row = z_buffer.data() + static_cast<std::size_t>(v) * width;
      int* tri_row = triangle_image_.data() + static_cast<std::size_t>(v) * width;
      for (int u = u_begin; u <= u_end; ++u) {
        const double x = ray_x[u];
        const double s0 = e0.x() * x + s0_row, s1 = e1.x() * x + s1_row, s2 = e2.x() * x + s2_row;
        const bool inside =
            (s0 >= 0.0 && s1 >= 0.0 && s2 >= 0.0) || (s0 <= 0.0 && s1 <= 0.0 && s2 <= 0.0);
        if (!inside)
          continue;
        const double denominator = normal.x() * x + n_row;
        if (denominator == 0.0)
          continue;
        const double depth = plane / denominator;
        if (depth > kNearPlaneM && depth < z_row[u]) {
          z_row[u] = depth;
          tri_row[u] = tri_id;
        }
      }
    }
  }

  depth_image_.resize(n_pixels);
  for (std::size_t p = 0; p < n_pixels; ++p)
    depth_image_[p] = triangle_image_[p] >= 0 ? static_cast<float>(z_buffer[p])
                                              : std::numeric_limits<float>::quiet_NaN();
}

std::vector<bool>
VirtualScanner::edgeShadow() const
{
  const int r = parameters_.edge_shadow_px;
  if (r == 0)
    return {};
  const int width = parameters_.intrinsics.width, height = parameters_.intrinsics.height;
  const float jump = parameters_.edge_jump_m;
  std::vector<bool> shadowed(depth_image_.size(), false);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const std::size_t p = static_cast<std::size_t>(v) * width + u;
      const float z = depth_image_[p];
      if (std::isnan(z))
        continue;
      for (int dv = std::max(-r, -v); dv <= std::min(r, height - 1 - v) && !shadowed[p]; ++dv)
        for (int du = std::max(-r, -u); du <= std::min(r, width - 1 - u); ++du)
          if (depth_image_[p + static_cast<std::ptrdiff_t>(dv) * width + du] < z - jump) {
            shadowed[p] = true;
            break;
          }
    }
  return shadowed;
}

void
VirtualScanner::measure()
{
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::mt19937 engine(parameters_.seed);
  // Box-Muller on the engine's raw output (not std::normal_distribution, whose algorithm is
  // implementation-defined) keeps the noise identical across standard libraries for a seed.
  auto uniform_open01 = [&engine]() {
    return (static_cast<double>(engine()) + 0.5) * (1.0 / 4294967296.0);
  };
  auto gaussian = [&uniform_open01]() {
    const double r = std::sqrt(-2.0 * std::log(uniform_open01()));
    return r * std::cos(2.0 * M_PI * uniform_open01());
  };

  const CameraIntrinsics& in = parameters_.intrinsics;
  const bool drop_grazing = parameters_.max_incidence_deg < 90.f;
  const double min_cos_incidence = std::cos(parameters_.max_incidence_deg * M_PI / 180.0);
  auto grazing = [&](std::size_t p) {
    const Eigen::Vector3i& idx = mesh_->triangles[static_cast<std::size_t>(triangle_image_[p])];
    const Eigen::Vector3d a = mesh_->vertices[idx[0]].cast<double>();
    const Eigen::Vector3d b = mesh_->vertices[idx[1]].cast<double>();
    const Eigen::Vector3d c = mesh_->vertices[idx[2]].cast<double>();
    const Eigen::Vector3d normal = (b - a).cross(c - a);
    const double u = static_cast<double>(p % in.width), v = static_cast<double>(p / in.width);
    const Eigen::Vector3d ray = camera_rotation_ * Eigen::Vector3d((u - in.cx) / in.fx,
                                                                   (v - in.cy) / in.fy, 1.0);
    return std::abs(normal.dot(ray)) < min_cos_incidence * normal.norm() * ray.norm();
  };

  const std::vector<bool> shadowed = edgeShadow();
  visible_pixel_count_ = 0;
  for (std::size_t p = 0; p < depth_image_.size(); ++p) {
    float z = depth_image_[p];
    if (std::isnan(z))
      continue;
    if (z < parameters_.min_depth_m || z > parameters_.max_depth_m ||
        (drop_grazing && grazing(p)) || (!shadowed.empty() && shadowed[p])) {
      depth_image_[p] = nan;
      triangle_image_[p] = -1;
      continue;
    }
    if (parameters_.add_noise) {
      z = static_cast<float>(z + parameters_.noise_scale * noiseSigma(z) * gaussian());
      // Only reachable with min_depth_m near 0, where the model does not apply anyway.
      if (!(z > 0.f)) {
        depth_image_[p] = nan;
        triangle_image_[p] = -1;
        continue;
      }
      depth_image_[p] = z;
    }
    ++visible_pixel_count_;
  }
}

}  // namespace pcl_grasp

template void pcl_grasp::VirtualScanner::scan<pcl::PointXYZ>(pcl::PointCloud<pcl::PointXYZ>&);
template void
pcl_grasp::VirtualScanner::scan<pcl::PointXYZRGB>(pcl::PointCloud<pcl::PointXYZRGB>&);
template void
pcl_grasp::VirtualScanner::scan<pcl::PointNormal>(pcl::PointCloud<pcl::PointNormal>&);
