#pragma once

#include <pcl_grasp/io/geometry.h>

#include <string>
#include <string_view>

namespace pcl_grasp
{
namespace io
{
/** Parses a PCD file held in memory; name (normally the path) prefixes every error message.
 *
 * PCL's PCD, v0.5 to v0.7: DATA ascii, binary and binary_compressed (LZF). Fields x y z are
 * required; normal_x normal_y normal_z and rgb / rgba are read when present. The header is checked
 * for consistency (WIDTH * HEIGHT == POINTS, SIZE/TYPE/COUNT per field) and against the bytes
 * that follow before anything is allocated.
 *
 * Throws InputError "<name>: <problem>" for malformed, truncated or inconsistent content,
 * out-of-range face indices, or a file with no (finite) points. */
Geometry readPcd(std::string_view bytes, const std::string& name, const ReadLimits& limits = {});

/** readPcd for a whole depth-camera frame: every point is kept where the file has it, non-finite
 * ones too (counted in dropped_non_finite, but not dropped), so that the points are the file's
 * WIDTH x HEIGHT image in row-major order (Geometry::width and height); colours as readPcd; a
 * `label` field (an integer of any size, as PCL's PointXYZRGBL and the mOSD scenes have) is read
 * into Geometry::labels. A file of only NaN points is valid. Throws InputError as readPcd for
 * malformed, truncated or inconsistent content. */
Geometry readOrganizedPcd(std::string_view bytes, const std::string& name,
                          const ReadLimits& limits = {});

}  // namespace io
}  // namespace pcl_grasp
