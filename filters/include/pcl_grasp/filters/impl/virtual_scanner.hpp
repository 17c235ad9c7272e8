#pragma once

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/filters/virtual_scanner.h>

#include <pcl/point_types.h>

#include <cmath>
#include <cstdint>
#include <limits>

namespace pcl_grasp
{
template <typename PointT>
void
VirtualScanner::scan(pcl::PointCloud<PointT>& output)
{
  renderAndMeasure();

  const CameraIntrinsics& in = parameters_.intrinsics;
  const int width = in.width, height = in.height;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const bool organized = parameters_.organized;

  output.clear();
  output.reserve(organized ? depth_image_.size() : visible_pixel_count_);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const std::size_t pixel = static_cast<std::size_t>(v) * width + u;
      const float depth = depth_image_[pixel];
      PointT point;
      if (std::isnan(depth)) {
        if (!organized)
          continue;
        point.x = point.y = point.z = nan;
        if constexpr (pcl::traits::has_normal_v<PointT>)
          point.normal_x = point.normal_y = point.normal_z = nan;
        output.push_back(point);
        continue;
      }
      // Back-projection of the pixel centre: the measured depth moves the point along its ray.
      const Eigen::Vector3d camera_point(depth * (u - in.cx) / in.fx, depth * (v - in.cy) / in.fy,
                                         depth);
      const Eigen::Vector3d world_point = camera_rotation_ * camera_point + camera_origin_;
      point.x = static_cast<float>(world_point.x());
      point.y = static_cast<float>(world_point.y());
      point.z = static_cast<float>(world_point.z());
      if constexpr (pcl::traits::has_normal_v<PointT>) {
        Eigen::Vector3f normal = mesh_->triangleNormal(triangle_image_[pixel]);
        if (normal.cast<double>().dot(camera_origin_ - world_point) < 0.0)
          normal = -normal;
        point.normal_x = normal.x();
        point.normal_y = normal.y();
        point.normal_z = normal.z();
      }
      output.push_back(point);
    }
  }
  if (organized) {
    output.width = static_cast<std::uint32_t>(width);
    output.height = static_cast<std::uint32_t>(height);
    output.is_dense = visible_pixel_count_ == depth_image_.size();
  }
  else {
    output.width = static_cast<std::uint32_t>(output.size());
    output.height = 1;
    output.is_dense = true;
  }
  output.sensor_origin_ = Eigen::Vector4f(parameters_.eye.x(), parameters_.eye.y(),
                                          parameters_.eye.z(), 0.f);
  output.sensor_orientation_ = Eigen::Quaternionf(camera_rotation_.cast<float>());
}

}  // namespace pcl_grasp
