#pragma once

#include <pcl_grasp/io/load_options.h>

#include <pcl/point_cloud.h>

#include <string>
#include <string_view>

namespace pcl_grasp
{
namespace io
{
/** Loads an object file (PCD, PLY, OBJ, STL, OFF) as a point cloud in metres, +Z up.
 *
 * A file with faces is sampled by area into options.mesh_points points (MeshSampler, seeded with
 * options.seed, so a seed always gives the same cloud); a point file (PCD, PLY without faces,
 * OBJ/OFF with only vertices) is returned as its points. Every point is mapped by
 * p = scale_to_m * (rotation * p_file).
 *
 * pcl::PointNormal: sampled points get their triangle's outward normal; file points get the file's
 * normals (rotated), or NaN normals when the file has none (report->has_normals tells).
 * pcl::PointXYZRGB: the file's colours (interpolated across a triangle when sampled), else black.
 * A PCD's VIEWPOINT becomes the cloud's sensor_origin_ and sensor_orientation_, mapped as the
 * points are (origin scaled and rotated, orientation rotated); otherwise they are PCL's defaults
 * (zero origin, identity).
 *
 * \code
 * pcl_grasp::io::LoadOptions options;
 * options.scale_to_m = pcl_grasp::io::parseUnitScale("mm");
 * options.rotation = pcl_grasp::io::upAxisRotation("+Y");
 * auto cloud = pcl_grasp::io::loadObject<pcl::PointXYZ>("mug.stl", options);
 * \endcode
 *
 * Throws InputError "<path>: ..." for a file that cannot be read, ParameterError for invalid
 * options. */
template <typename PointT>
typename pcl::PointCloud<PointT>::Ptr
loadObject(const std::string& path, const LoadOptions& options = {}, LoadReport* report = nullptr);

/** loadObject on bytes already in memory (e.g. received over a network, or from a fuzzer); name
 * is used in messages only. Throws InputError "<name>: ..." as loadObject does. */
template <typename PointT>
typename pcl::PointCloud<PointT>::Ptr
loadObjectFromBuffer(std::string_view bytes, FileFormat format, const std::string& name,
                     const LoadOptions& options = {}, LoadReport* report = nullptr);

}  // namespace io
}  // namespace pcl_grasp
