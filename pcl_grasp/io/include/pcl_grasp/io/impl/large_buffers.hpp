#pragma once

// Large output buffers of the loaders, shared by the readers (src/io) and loadObject; not part of
// the public API.

#include <cstddef>
#include <vector>

namespace pcl_grasp
{
namespace io
{
namespace detail
{
/** Advises the kernel to back the whole 2 MiB pages inside [data, data + bytes) with transparent
 * huge pages. Only a hint, for large buffers not yet written: faulting fresh memory in 4 KiB pages
 * was a large part of the load time of files with millions of points. */
void adviseHugePages(const void* data, std::size_t bytes);

/** v.reserve(n) (n already bounded by the caller), with the new buffer advised onto huge pages. */
template <typename T, typename Allocator>
void
reserveLarge(std::vector<T, Allocator>& v, std::size_t n)
{
  const bool grows = n > v.capacity();
  v.reserve(n);
  if (grows)
    adviseHugePages(v.data(), v.capacity() * sizeof(T));
}

}  // namespace detail
}  // namespace io
}  // namespace pcl_grasp
