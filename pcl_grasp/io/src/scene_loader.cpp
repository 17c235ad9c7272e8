#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/io/geometry_reader.h>
#include <pcl_grasp/io/pcd_reader.h>
#include <pcl_grasp/io/scene_loader.h>

#include "reader_detail.h"

#include <cmath>
#include <limits>

namespace pcl_grasp
{
namespace io
{
namespace
{
Geometry
readSceneGeometry(std::string_view bytes, FileFormat format, const std::string& name,
                  const ReadLimits& limits)
{
  if (format == FileFormat::pcd)
    return readOrganizedPcd(bytes, name, limits);
  if (format == FileFormat::stl)
    throw InputError(name + ": an STL file is a mesh, not a frame of points");
  Geometry geometry = readGeometryFromBuffer(bytes, format, name, limits);
  if (geometry.isMesh())
    throw InputError(name + ": the file has faces (a mesh), not a frame of points");
  return geometry;
}

pcl::PointCloud<pcl::PointXYZRGBA>::Ptr
cloudFromGeometry(const Geometry& geometry, SceneLoadReport* report)
{
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGBA>>();
  cloud->resize(geometry.points.size());
  const bool colour = geometry.colors.size() == geometry.points.size() && !geometry.colors.empty();
  std::size_t finite = 0;
  for (std::size_t i = 0; i < geometry.points.size(); ++i) {
    pcl::PointXYZRGBA& p = (*cloud)[i];
    const Eigen::Vector3f& q = geometry.points[i];
    if (q.allFinite()) {
      p.getVector3fMap() = q;
      ++finite;
    }
    else
      p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
    if (colour) {
      p.r = geometry.colors[i][0];
      p.g = geometry.colors[i][1];
      p.b = geometry.colors[i][2];
    }
    else
      p.r = p.g = p.b = 0;
    p.a = 255;
  }
  const bool organized = geometry.height > 1 &&
                         static_cast<std::size_t>(geometry.width) * geometry.height ==
                             geometry.points.size();
  if (organized) {
    cloud->width = geometry.width;
    cloud->height = geometry.height;
  }
  else {
    cloud->width = static_cast<std::uint32_t>(cloud->size());
    cloud->height = 1;
  }
  cloud->is_dense = finite == cloud->size();
  if (geometry.viewpoint) {
    const Eigen::Vector3f& origin = geometry.viewpoint->origin;
    cloud->sensor_origin_ = Eigen::Vector4f(origin.x(), origin.y(), origin.z(), 0.f);
    cloud->sensor_orientation_ = geometry.viewpoint->orientation;
  }
  if (report) {
    report->format = geometry.format;
    report->organized = organized;
    report->width = cloud->width;
    report->height = cloud->height;
    report->has_colour = colour;
    report->has_viewpoint = geometry.viewpoint.has_value();
    report->points = cloud->size();
    report->finite_points = finite;
  }
  return cloud;
}
}  // namespace

pcl::PointCloud<pcl::PointXYZRGBA>::Ptr
loadScene(const std::string& path, const ReadLimits& limits, SceneLoadReport* report)
{
  const std::string bytes = readFileBytes(path, limits);
  return loadSceneFromBuffer(bytes, detail::detectFormat(path, bytes), path, limits, report);
}

pcl::PointCloud<pcl::PointXYZRGBA>::Ptr
loadSceneFromBuffer(std::string_view bytes, FileFormat format, const std::string& name,
                    const ReadLimits& limits, SceneLoadReport* report)
{
  return cloudFromGeometry(readSceneGeometry(bytes, format, name, limits), report);
}

std::vector<std::uint32_t>
loadSceneLabels(const std::string& path, const ReadLimits& limits)
{
  const std::string bytes = readFileBytes(path, limits);
  if (detail::detectFormat(path, bytes) != FileFormat::pcd)
    throw InputError(path + ": per-point labels are read from a PCD file's label field only");
  Geometry geometry = readOrganizedPcd(bytes, path, limits);
  if (geometry.labels.size() != geometry.points.size())
    throw InputError(path + ": the PCD file has no integer 'label' field");
  return std::move(geometry.labels);
}

}  // namespace io
}  // namespace pcl_grasp
