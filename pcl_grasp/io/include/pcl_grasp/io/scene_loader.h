#pragma once

#include <pcl_grasp/io/file_format.h>
#include <pcl_grasp/io/geometry.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace pcl_grasp
{
namespace io
{
/** What loadScene found besides the points. */
struct SceneLoadReport
{
  FileFormat format = FileFormat::pcd;
  /** An image of width x height points (a PCD with HEIGHT > 1). */
  bool organized = false;
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  /** The file has colours (rgb or rgba); without, every point is black. */
  bool has_colour = false;
  /** The file has a VIEWPOINT (it is the cloud's sensor_origin_ and sensor_orientation_). */
  bool has_viewpoint = false;
  std::size_t points = 0;
  std::size_t finite_points = 0;
};

/** Loads a whole depth-camera frame, in metres, as PCL keeps it: a PCD keeps its layout (an
 * organized cloud when its HEIGHT is above 1, with NaN points where the camera measured nothing;
 * readOrganizedPcd, the project's hardened reader), its colours (black without) and its
 * VIEWPOINT (sensor_origin_ and sensor_orientation_); a PLY, OBJ or OFF file of points becomes an
 * unorganized cloud (non-finite points dropped). Throws InputError "<path>: ..." for a file that
 * cannot be read, is malformed, has faces (a mesh is not a frame) or exceeds the limits. */
pcl::PointCloud<pcl::PointXYZRGBA>::Ptr
loadScene(const std::string& path, const ReadLimits& limits = {},
          SceneLoadReport* report = nullptr);

/** loadScene on bytes already in memory (a fuzzer, a network message); name is used in messages
 * only. */
pcl::PointCloud<pcl::PointXYZRGBA>::Ptr
loadSceneFromBuffer(std::string_view bytes, FileFormat format, const std::string& name,
                    const ReadLimits& limits = {}, SceneLoadReport* report = nullptr);

/** The per-point labels of a PCD frame (an integer `label` field), one per point in the file's
 * order (row-major for an organized frame): ground truth for evaluation only, which the pipeline
 * never reads. Throws InputError "<path>: ..." for a file without a label field, and as
 * loadScene. */
std::vector<std::uint32_t>
loadSceneLabels(const std::string& path, const ReadLimits& limits = {});

}  // namespace io
}  // namespace pcl_grasp
