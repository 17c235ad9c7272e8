#include "geometry_loader_fuzzing.h"

#include "fuzz_support.h"

#include <pcl_grasp/io/geometry_reader.h>
#include <pcl_grasp/io/object_loader.h>

#include <pcl/point_types.h>

#include <string>

namespace pcl_grasp
{
namespace fuzz
{
namespace
{
constexpr std::size_t kMeshPoints = 200;

void
checkGeometry(const io::Geometry& geometry, const char* target)
{
  const std::size_t n = geometry.points.size();
  check(n > 0, target, "geometry without points accepted");
  for (const auto& p : geometry.points)
    check(isFinite(p), target, "non-finite point kept");
  for (const auto& t : geometry.triangles)
    for (int c = 0; c < 3; ++c)
      check(t[c] >= 0 && static_cast<std::size_t>(t[c]) < n, target,
            "triangle index " + std::to_string(t[c]) + " out of range for " + std::to_string(n) +
                " points");
  check(geometry.normals.empty() || geometry.normals.size() == n, target,
        "normals not one per point");
  check(geometry.colors.empty() || geometry.colors.size() == n, target,
        "colours not one per point");
  if (geometry.viewpoint) {
    check(isFinite(geometry.viewpoint->origin), target, "non-finite VIEWPOINT origin kept");
    check(std::abs(geometry.viewpoint->orientation.norm() - 1.f) < 1e-5f, target,
          "VIEWPOINT orientation of non-unit length kept");
  }
}

template <typename PointT>
void
checkCloud(const pcl::PointCloud<PointT>& cloud, const io::LoadReport& report, const char* target)
{
  check(!cloud.empty(), target, "empty cloud returned");
  check(cloud.size() == report.points_out, target, "report.points_out differs from the cloud");
  if (report.was_mesh)
    check(cloud.size() == kMeshPoints, target, "a sampled mesh gave " +
                                                   std::to_string(cloud.size()) + " points");
  check(isFinite(cloud.sensor_origin_.template head<3>()), target, "non-finite sensor origin");
  check(std::abs(cloud.sensor_orientation_.norm() - 1.f) < 1e-4f, target,
        "sensor orientation of non-unit length");
  for (const auto& p : cloud) {
    check(isFinite(p.getVector3fMap()), target, "non-finite point in the cloud");
    if constexpr (pcl::traits::has_normal_v<PointT>) {
      if (report.was_mesh) {
        const Eigen::Vector3f n = p.getNormalVector3fMap();
        check(isFinite(n) && std::abs(n.norm() - 1.f) < 1e-3f, target,
              "sampled point without a unit normal");
      }
    }
  }
}

template <typename PointT>
void
load(const std::string& bytes, io::FileFormat format, const char* target)
{
  io::LoadOptions options;
  options.mesh_points = kMeshPoints;
  options.seed = 7;
  io::LoadReport report;
  const auto cloud = io::loadObjectFromBuffer<PointT>(bytes, format, target, options, &report);
  check(cloud != nullptr, target, "null cloud returned");
  checkCloud(*cloud, report, target);
}
}  // namespace

void
fuzzGeometryLoader(const std::uint8_t* data, std::size_t size, io::FileFormat format,
                   const char* target)
{
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const bool read = acceptsOrRefuses([&] {
    checkGeometry(io::readGeometryFromBuffer(bytes, format, target), target);
  });
  const bool loaded = acceptsOrRefuses([&] { load<pcl::PointNormal>(bytes, format, target); });
  // A mesh whose triangles all have zero area reads fine but cannot be sampled.
  check(read || !loaded, target, "loadObject accepted what readGeometry refused");
  if (loaded)
    acceptsOrRefuses([&] { load<pcl::PointXYZRGB>(bytes, format, target); });
}

}  // namespace fuzz
}  // namespace pcl_grasp
