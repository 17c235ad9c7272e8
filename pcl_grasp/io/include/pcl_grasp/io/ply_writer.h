#pragma once

#include <pcl_grasp/core/triangle_mesh.h>

#include <string>

namespace pcl_grasp
{
namespace io
{
enum class PlyEncoding
{
  ascii,
  binary_little_endian,
  binary_big_endian
};

/** Writes a triangle mesh as PLY (float x y z vertices, uchar-count int-index faces).
 * Throws InputError if the file cannot be written. */
void writePlyMesh(const std::string& path, const TriangleMesh& mesh,
                  PlyEncoding encoding = PlyEncoding::binary_little_endian);

}  // namespace io
}  // namespace pcl_grasp
