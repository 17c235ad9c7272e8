#pragma once

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/filters/mesh_sampler.h>
#include <pcl_grasp/io/geometry_reader.h>
#include <pcl_grasp/io/impl/large_buffers.hpp>
#include <pcl_grasp/io/mesh_loader.h>
#include <pcl_grasp/io/object_loader.h>

#include <pcl/point_types.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>

namespace pcl_grasp
{
namespace io
{
namespace detail
{
/** Colour at a point inside triangle tri of a mesh, interpolated from its corners' colours. */
inline Eigen::Vector3f
interpolateColor(const Geometry& geometry, std::size_t tri, const Eigen::Vector3f& p)
{
  const Eigen::Vector3i& t = geometry.triangles[tri];
  const Eigen::Vector3d a = geometry.points[t[0]].cast<double>();
  const Eigen::Vector3d v0 = geometry.points[t[1]].cast<double>() - a;
  const Eigen::Vector3d v1 = geometry.points[t[2]].cast<double>() - a;
  const Eigen::Vector3d v2 = p.cast<double>() - a;
  const double d00 = v0.dot(v0), d01 = v0.dot(v1), d11 = v1.dot(v1);
  const double d20 = v2.dot(v0), d21 = v2.dot(v1);
  const double denominator = d00 * d11 - d01 * d01;
  double u = 0.0, v = 0.0;
  if (denominator > 0.0) {
    u = std::clamp((d11 * d20 - d01 * d21) / denominator, 0.0, 1.0);
    v = std::clamp((d00 * d21 - d01 * d20) / denominator, 0.0, 1.0 - u);
  }
  return static_cast<float>(1.0 - u - v) * geometry.colors[t[0]].cast<float>() +
         static_cast<float>(u) * geometry.colors[t[1]].cast<float>() +
         static_cast<float>(v) * geometry.colors[t[2]].cast<float>();
}

template <typename PointT>
void
setColor(PointT& point, const Eigen::Vector3f& rgb)
{
  point.r = static_cast<std::uint8_t>(std::lround(std::clamp(rgb[0], 0.f, 255.f)));
  point.g = static_cast<std::uint8_t>(std::lround(std::clamp(rgb[1], 0.f, 255.f)));
  point.b = static_cast<std::uint8_t>(std::lround(std::clamp(rgb[2], 0.f, 255.f)));
}

/** The cloud of a geometry just read: transformed, and sampled if it is a mesh; name (the path)
 * prefixes errors. */
template <typename PointT>
typename pcl::PointCloud<PointT>::Ptr
cloudFromGeometry(Geometry geometry, const std::string& name, const LoadOptions& options,
                  LoadReport* report)
{
  transformGeometry(geometry, options);

  auto cloud = std::make_shared<pcl::PointCloud<PointT>>();
  LoadReport info;
  info.format = geometry.format;
  info.vertices = geometry.points.size();
  info.faces = geometry.triangles.size();
  info.dropped_non_finite = geometry.dropped_non_finite;
  info.dropped_faces = geometry.dropped_faces;
  info.was_mesh = geometry.isMesh();

  if (geometry.isMesh()) {
    bool need_colors = false;
    if constexpr (pcl::traits::has_color_v<PointT>)
      need_colors = !geometry.colors.empty();
    auto mesh = std::make_shared<TriangleMesh>();
    if (need_colors) {
      *mesh = toTriangleMesh(geometry);  // the colours are interpolated on geometry below
    }
    else {
      mesh->vertices = std::move(geometry.points);
      mesh->triangles = std::move(geometry.triangles);
    }
    MeshSampler sampler;
    sampler.setInputMesh(std::move(mesh));
    sampler.setParameters({options.mesh_points, options.seed});
    try {
      sampler.sample(*cloud);
    }
    catch (const InputError& e) {
      throw InputError(name + ": " + e.what());  // e.g. a mesh whose triangles all have zero area
    }
    if constexpr (pcl::traits::has_color_v<PointT>) {
      if (need_colors) {
        const auto& triangles = sampler.getTriangleIndices();
        for (std::size_t i = 0; i < cloud->size(); ++i)
          detail::setColor((*cloud)[i], detail::interpolateColor(geometry, triangles[i],
                                                                 (*cloud)[i].getVector3fMap()));
      }
    }
    info.has_normals = pcl::traits::has_normal_v<PointT>;
  }
  else {
    // Sized once and filled in place: no per-point growth checks or reallocation.
    reserveLarge(cloud->points, geometry.points.size());
    cloud->resize(geometry.points.size());
    const bool file_normals = !geometry.normals.empty();
    for (std::size_t i = 0; i < geometry.points.size(); ++i) {
      PointT& point = (*cloud)[i];
      point.getVector3fMap() = geometry.points[i];
      if constexpr (pcl::traits::has_normal_v<PointT>) {
        // Unknown normals are NaN, PCL's convention, so that a later stage estimates them.
        const Eigen::Vector3f n =
            file_normals ? geometry.normals[i]
                         : Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
        point.normal_x = n.x();
        point.normal_y = n.y();
        point.normal_z = n.z();
        point.curvature = 0.f;
      }
      if constexpr (pcl::traits::has_color_v<PointT>) {
        if (!geometry.colors.empty())
          detail::setColor(point, geometry.colors[i].cast<float>());
      }
    }
    info.has_normals = pcl::traits::has_normal_v<PointT> && file_normals;
  }
  cloud->width = static_cast<std::uint32_t>(cloud->size());
  cloud->height = 1;
  cloud->is_dense = true;
  if (geometry.viewpoint) {
    const Eigen::Vector3f& origin = geometry.viewpoint->origin;
    cloud->sensor_origin_ = Eigen::Vector4f(origin.x(), origin.y(), origin.z(), 0.f);
    cloud->sensor_orientation_ = geometry.viewpoint->orientation;
  }
  info.points_out = cloud->size();
  if (report)
    *report = info;
  return cloud;
}
}  // namespace detail

template <typename PointT>
typename pcl::PointCloud<PointT>::Ptr
loadObject(const std::string& path, const LoadOptions& options, LoadReport* report)
{
  validateLoadOptions(options);
  return detail::cloudFromGeometry<PointT>(readGeometry(path, options.limits), path, options,
                                           report);
}

template <typename PointT>
typename pcl::PointCloud<PointT>::Ptr
loadObjectFromBuffer(std::string_view bytes, FileFormat format, const std::string& name,
                     const LoadOptions& options, LoadReport* report)
{
  validateLoadOptions(options);
  return detail::cloudFromGeometry<PointT>(
      readGeometryFromBuffer(bytes, format, name, options.limits), name, options, report);
}

}  // namespace io
}  // namespace pcl_grasp
