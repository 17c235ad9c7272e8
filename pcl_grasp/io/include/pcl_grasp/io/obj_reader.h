#pragma once

#include <pcl_grasp/io/geometry.h>

#include <string>
#include <string_view>

namespace pcl_grasp
{
namespace io
{
/** Parses an OBJ file held in memory; name (normally the path) prefixes every error message.
 *
 * Wavefront OBJ: "v" (with optional w or r g b), "f" with v, v/vt, v/vt/vn and v//vn corners,
 * negative (relative) indices and n-gons. Other statements (vt, vn, g, o, s, usemtl, mtllib, l, p,
 * ...) are ignored.
 *
 * Throws InputError "<name>: <problem>" for malformed, truncated or inconsistent content,
 * out-of-range face indices, or a file with no (finite) points. */
Geometry readObj(std::string_view bytes, const std::string& name, const ReadLimits& limits = {});

}  // namespace io
}  // namespace pcl_grasp
