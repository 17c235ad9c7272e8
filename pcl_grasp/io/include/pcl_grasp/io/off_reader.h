#pragma once

#include <pcl_grasp/io/geometry.h>

#include <string>
#include <string_view>

namespace pcl_grasp
{
namespace io
{
/** Parses an OFF file held in memory; name (normally the path) prefixes every error message.
 *
 * Geomview OFF, with the optional ST, C and N prefixes (COFF, NOFF, CNOFF, STOFF, ...): vertex
 * normals and colours are read, texture coordinates and face colours ignored; '#' comments.
 * Binary OFF is rejected.
 *
 * Throws InputError "<name>: <problem>" for malformed, truncated or inconsistent content,
 * out-of-range face indices, or a file with no (finite) points. */
Geometry readOff(std::string_view bytes, const std::string& name, const ReadLimits& limits = {});

}  // namespace io
}  // namespace pcl_grasp
