#pragma once

// LZF decompression for PCD binary_compressed data; not installed.

#include <cstddef>

namespace pcl_grasp
{
namespace io
{
namespace detail
{
/** Maximum ratio of decompressed to compressed bytes that LZF can reach (a 3-byte back
 * reference expands to at most 264 bytes). */
constexpr std::size_t kMaxLzfExpansion = 88;

/** Decompresses in into out, bounds-checking every read and write; returns the bytes written, or
 * 0 if the data is corrupt or does not fit into out_size. */
std::size_t lzfDecompress(const unsigned char* in, std::size_t in_size, unsigned char* out,
                          std::size_t out_size);

}  // namespace detail
}  // namespace io
}  // namespace pcl_grasp
