#pragma once

#include <pcl_grasp/io/geometry.h>

#include <string>
#include <string_view>

namespace pcl_grasp
{
namespace io
{
/** Parses a PLY file held in memory; name (normally the path) prefixes every error message.
 *
 * PLY: ascii, binary_little_endian and binary_big_endian; any scalar property type (char ... double
 * and the int8 ... float64 aliases), list properties of any count and index type, extra elements
 * skipped. Faces come from element "face" with list "vertex_indices" or "vertex_index"; normals
 * from nx ny nz (or normal_x ...), colours from red green blue (or r g b, diffuse_red ...).
 *
 * Throws InputError "<name>: <problem>" for malformed, truncated or inconsistent content,
 * out-of-range face indices, or a file with no (finite) points. */
Geometry readPly(std::string_view bytes, const std::string& name, const ReadLimits& limits = {});

}  // namespace io
}  // namespace pcl_grasp
