#pragma once

#include <pcl_grasp/io/file_format.h>

#include <cstddef>
#include <cstdint>

namespace pcl_grasp
{
namespace fuzz
{
/** The loader fuzz targets' body: bytes -> readGeometryFromBuffer and loadObjectFromBuffer (as
 * PointNormal and PointXYZRGB, so meshes are sampled with normals and colours), with the default
 * ReadLimits. Checks every documented invariant of what comes back: at least one point, all
 * finite; triangle indices in range; normals and colours empty or one per point; a sampled mesh
 * gives exactly mesh_points points with finite unit normals. */
void fuzzGeometryLoader(const std::uint8_t* data, std::size_t size, io::FileFormat format,
                        const char* target);

}  // namespace fuzz
}  // namespace pcl_grasp
