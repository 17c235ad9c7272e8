#pragma once

#include <pcl_grasp/core/errors.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <sensor_msgs/PointCloud2.h>

#include <cstddef>
#include <string>

namespace pcl_grasp_ros
{
/** A PointCloud2 that cannot be used. kind() names the check that failed ("fields",
 * "point_step", "row_step", "data_size", "endianness", "empty", "too_large", "no_finite_points"),
 * so that the node throttles its log per kind of problem, not per message. */
class CloudMessageError : public pcl_grasp::InputError
{
public:
  CloudMessageError(std::string kind, const std::string& message)
    : pcl_grasp::InputError(message), kind_(std::move(kind))
  {
  }
  const std::string&
  kind() const
  {
    return kind_;
  }

private:
  std::string kind_;
};

/** Checks a sensor_msgs/PointCloud2 against its own description and copies its x, y, z into a
 * pcl::PointCloud<pcl::PointXYZ>, keeping the layout (an organized cloud stays width x height,
 * NaN points included) and every other field out (rgb, intensity, normals: the pipeline reads
 * coordinates only).
 *
 * pcl::fromROSMsg would copy the whole message into a PCLPointCloud2 first and trusts the
 * description; a camera driver's, a bag's or a bad publisher's message is checked here instead:
 * - x, y and z fields present, each FLOAT32 or FLOAT64 with count 1, inside point_step;
 * - row_step >= width * point_step (rows may be padded), data.size() == row_step * height;
 * - little-endian data (the only kind PCL and every driver here write);
 * - at least one point, at most max_points, at least one with three finite coordinates.
 * Each failure throws CloudMessageError naming the field and the values. */
class CloudMessageReader
{
public:
  /** Most points a message may have (default 10 000 000, the pipeline's own limit). */
  explicit CloudMessageReader(std::size_t max_points = 10'000'000) : max_points_(max_points) {}

  /** Fills cloud (header: frame_id, stamp in microseconds, as pcl_conversions does; width,
   * height, is_dense) and returns the number of finite points. */
  std::size_t
  read(const sensor_msgs::PointCloud2& message, pcl::PointCloud<pcl::PointXYZ>& cloud) const;

  /** Only the description checks of read() (no copy); throws as read() except
   * "no_finite_points". */
  void
  checkLayout(const sensor_msgs::PointCloud2& message) const;

  static const char*
  getClassName()
  {
    return "CloudMessageReader";
  }

private:
  std::size_t max_points_;
};

}  // namespace pcl_grasp_ros
