#pragma once

#include <pcl_grasp/io/file_format.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace pcl_grasp
{
namespace io
{
/** Bounds on what a reader accepts, so that a corrupt or hostile file cannot exhaust memory. Every
 * count a file declares is also checked against the bytes that actually follow it. */
struct ReadLimits
{
  /** Largest file (and decompressed PCD payload), bytes. */
  std::uint64_t max_file_bytes = 2ull << 30;
  /** Most points (vertices), and most faces, in one file. A household object's mesh has 10^4 to
   * 10^5 faces; 10 million points is already a very dense scan. */
  std::uint64_t max_elements = 10'000'000;
};

/** The pose of the sensor that took a point set, in the file's frame: a PCD's VIEWPOINT line
 * (translation, then quaternion w x y z), PCL's sensor_origin_ and sensor_orientation_. */
struct Viewpoint
{
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();  ///< unit length
};

/** Raw geometry of a file: vertices (file units), triangles (empty for a point set), optional
 * per-vertex normals/colours if present.
 *
 * normals and colors are either empty or hold one entry per point. Polygons are fan-triangulated.
 * Points with a non-finite coordinate are removed (with the faces using them) and counted. */
struct Geometry
{
  std::vector<Eigen::Vector3f> points;
  std::vector<Eigen::Vector3i> triangles;
  std::vector<Eigen::Vector3f> normals;
  std::vector<Eigen::Matrix<std::uint8_t, 3, 1>> colors;
  FileFormat format = FileFormat::ply;
  std::size_t dropped_non_finite = 0;  ///< points removed for a NaN or infinite coordinate
  std::size_t dropped_faces = 0;       ///< faces removed: fewer than 3 corners, or a removed point
  /** A PCD file's VIEWPOINT, when it has one (PCL writes "0 0 0 1 0 0 0" when the pose is not
   * known, which reads as an origin of zero). */
  std::optional<Viewpoint> viewpoint;
  /** readOrganizedPcd only: the file's WIDTH and HEIGHT (points holds width * height entries,
   * row-major, non-finite ones kept); 0 otherwise. */
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  /** readOrganizedPcd only: a `label` field's values, one per point, if the file has one. */
  std::vector<std::uint32_t> labels;

  bool isMesh() const { return !triangles.empty(); }
};

}  // namespace io
}  // namespace pcl_grasp
