#pragma once

#include <pcl_grasp/io/geometry.h>

#include <string>
#include <string_view>

namespace pcl_grasp
{
namespace io
{
/** Parses an STL file held in memory; name (normally the path) prefixes every error message.
 *
 * STL, ascii and binary. A file starting with "solid" is ascii unless its size is exactly
 * 84 + 50 * n for the triangle count n in its header and it does not look like text. Identical
 * vertices are welded, so that a closed solid comes back as an indexed mesh.
 *
 * Throws InputError "<name>: <problem>" for malformed, truncated or inconsistent content,
 * out-of-range face indices, or a file with no (finite) points. */
Geometry readStl(std::string_view bytes, const std::string& name, const ReadLimits& limits = {});

}  // namespace io
}  // namespace pcl_grasp
