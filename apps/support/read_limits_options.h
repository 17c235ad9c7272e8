#pragma once

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/io/geometry.h>

#include <boost/program_options.hpp>

#include <cstdint>
#include <limits>
#include <string>

namespace pcl_grasp_apps
{
/** --max-file-mb in bytes. Throws ParameterError unless 1 <= megabytes and the bytes fit in 64
 * bits. Signed, so that "-1" is refused instead of wrapping to a huge limit. */
inline std::uint64_t
maxFileBytesFromMegabytes(std::int64_t megabytes)
{
  constexpr std::int64_t largest = std::numeric_limits<std::int64_t>::max() >> 20;
  if (megabytes < 1 || megabytes > largest)
    throw pcl_grasp::ParameterError("--max-file-mb must be in [1, " + std::to_string(largest) +
                                    "], got " + std::to_string(megabytes));
  return static_cast<std::uint64_t>(megabytes) << 20;
}

/** --max-points as ReadLimits::max_elements. Throws ParameterError unless points >= 1. */
inline std::uint64_t
maxElementsFromPoints(std::int64_t points)
{
  if (points < 1)
    throw pcl_grasp::ParameterError("--max-points must be >= 1, got " + std::to_string(points));
  return static_cast<std::uint64_t>(points);
}

/** Adds --max-file-mb and --max-points (the bounds of every file read; defaults: what limits
 * holds now). limits is written when the variables map is notified, so it must outlive that. */
inline void
addReadLimitOptions(boost::program_options::options_description& options,
                    pcl_grasp::io::ReadLimits& limits)
{
  namespace po = boost::program_options;
  options.add_options()(
      "max-file-mb",
      po::value<std::int64_t>()
          ->default_value(static_cast<std::int64_t>(limits.max_file_bytes >> 20))
          ->notifier([&limits](std::int64_t mb) {
            limits.max_file_bytes = maxFileBytesFromMegabytes(mb);
          }),
      "largest object file read (MiB; also bounds a compressed PCD's decompressed data)")(
      "max-points",
      po::value<std::int64_t>()
          ->default_value(static_cast<std::int64_t>(limits.max_elements))
          ->notifier([&limits](std::int64_t points) {
            limits.max_elements = maxElementsFromPoints(points);
          }),
      "most points, vertices or faces read from one file");
}

}  // namespace pcl_grasp_apps
