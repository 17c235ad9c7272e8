#pragma once

#include <pcl_grasp/io/geometry.h>

#include <string>
#include <string_view>

namespace pcl_grasp
{
namespace io
{
/** Reads the geometry of a PCD, PLY, OBJ, STL or OFF file (format from detectFileFormat).
 *
 * Throws InputError "<path>: <problem>" for a missing file, a directory, an empty or oversized
 * file, an unknown format, and any malformed, truncated or inconsistent content; never allocates
 * from a declared count that the file's bytes cannot back. */
Geometry readGeometry(const std::string& path, const ReadLimits& limits = {});

/** Reads geometry from bytes already in memory; name is used in messages only. Used by
 * readGeometry, and by fuzzers. */
Geometry readGeometryFromBuffer(std::string_view bytes, FileFormat format,
                                const std::string& name, const ReadLimits& limits = {});

/** Reads a whole file into memory after checking that it exists, is a regular file, is not empty
 * and is within limits.max_file_bytes. Throws InputError naming the file otherwise. */
std::string readFileBytes(const std::string& path, const ReadLimits& limits = {});

}  // namespace io
}  // namespace pcl_grasp
