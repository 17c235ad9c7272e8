#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace pcl_grasp
{
namespace detail
{
/** A count per cell, keyed by a packed 64-bit cell key: an open-addressing hash table (linear
 * probing, a power-of-two capacity at most half full). VoxelNeighbourOutlierRemoval looks up
 * several cells per point, many of them empty; std::unordered_map's node chains made that about
 * twice as slow. */
class CellCountTable
{
public:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t(0);

  /** Empties the table and sizes it for up to max_cells distinct keys. */
  void
  reset(std::size_t max_cells)
  {
    std::size_t capacity = 16;
    while (capacity < 2 * max_cells)
      capacity *= 2;
    keys_.assign(capacity, kEmpty);
    counts_.assign(capacity, 0);
    mask_ = capacity - 1;
  }

  /** Adds one to the count of key (never kEmpty). */
  void
  add(std::uint64_t key)
  {
    std::size_t slot = slotOf(key);
    while (keys_[slot] != key && keys_[slot] != kEmpty)
      slot = (slot + 1) & mask_;
    keys_[slot] = key;
    ++counts_[slot];
  }

  /** The count of key; 0 if it was never added. */
  std::uint32_t
  count(std::uint64_t key) const
  {
    for (std::size_t slot = slotOf(key);; slot = (slot + 1) & mask_) {
      if (keys_[slot] == key)
        return counts_[slot];
      if (keys_[slot] == kEmpty)
        return 0;
    }
  }

private:
  std::size_t
  slotOf(std::uint64_t key) const
  {
    // Fibonacci hashing: neighbouring cells (keys differing in low bits of each axis) spread out.
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 32) & mask_;
  }

  std::vector<std::uint64_t> keys_;
  std::vector<std::uint32_t> counts_;
  std::size_t mask_ = 0;
};

}  // namespace detail
}  // namespace pcl_grasp
