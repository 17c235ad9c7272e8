#pragma once

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/filters/voxel_neighbour_outlier_removal.h>

#include <pcl/common/point_tests.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

namespace pcl_grasp
{
namespace voxel_neighbour_detail
{
/** Bits of one axis's cell number in a packed key: x in the lowest, then y, then z. */
constexpr int kAxisBits = 21;
/** Cell numbers are stored relative to the selection's lowest cell plus one, so that the block
 * of every cell, one cell either side, stays within [0, 2^21) and keys of neighbours differ by
 * plain additions without carries. */
constexpr double kMaxCellSpan = static_cast<double>((1 << kAxisBits) - 3);
}  // namespace voxel_neighbour_detail

template <typename PointT>
void
VoxelNeighbourOutlierRemoval<PointT>::setParameters(const Parameters& parameters)
{
  if (!(parameters.cell_size_m > 0.f) || !std::isfinite(parameters.cell_size_m)) {
    std::ostringstream message;
    message << getClassName() << ": cell_size_m must be finite and > 0, got "
            << parameters.cell_size_m;
    throw ParameterError(message.str());
  }
  if (parameters.min_block_points < 1)
    throw ParameterError(getClassName() + ": min_block_points must be >= 1, got 0");
  parameters_ = parameters;
}

template <typename PointT>
void
VoxelNeighbourOutlierRemoval<PointT>::computeCellKeys()
{
  using namespace voxel_neighbour_detail;
  const auto& cloud = *this->input_;
  const double cell = parameters_.cell_size_m;
  const auto cellOf = [&](float coordinate) {
    return std::floor(static_cast<double>(coordinate) / cell);
  };

  std::array<double, 3> lo, hi;
  lo.fill(std::numeric_limits<double>::infinity());
  hi.fill(-std::numeric_limits<double>::infinity());
  for (const auto index : *this->indices_) {
    const auto& p = cloud[index];
    if (!pcl::isXYZFinite(p))
      continue;
    for (int axis = 0; axis < 3; ++axis) {
      lo[axis] = std::min(lo[axis], cellOf(p.data[axis]));
      hi[axis] = std::max(hi[axis], cellOf(p.data[axis]));
    }
  }
  for (int axis = 0; axis < 3; ++axis)
    if (hi[axis] - lo[axis] > kMaxCellSpan) {
      std::ostringstream message;
      message << getClassName() << ": cell_size_m = " << parameters_.cell_size_m
              << " is too small for the input's extent of " << (hi[axis] - lo[axis]) * cell
              << " m along " << "xyz"[axis] << ": more than 2^21 - 3 cells";
      throw ParameterError(message.str());
    }

  keys_.clear();
  for (const auto index : *this->indices_) {
    const auto& p = cloud[index];
    if (!pcl::isXYZFinite(p)) {
      keys_.push_back(kNoCell);
      continue;
    }
    std::uint64_t key = 0;
    for (int axis = 0; axis < 3; ++axis) {
      const double number = cellOf(p.data[axis]) - lo[axis] + 1.0;
      key |= static_cast<std::uint64_t>(number) << (kAxisBits * axis);
    }
    keys_.push_back(key);
  }
}

template <typename PointT>
void
VoxelNeighbourOutlierRemoval<PointT>::applyFilter(pcl::Indices& indices)
{
  using voxel_neighbour_detail::kAxisBits;
  indices.clear();
  this->removed_indices_->clear();
  computeCellKeys();

  // The table holds, for every cell, the points of the row of 3 cells along x centred on it
  // (each point is added to its own cell and its two x neighbours), so that a block's count is
  // the sum of 9 rows: 3 inserts and 9 look-ups per point instead of 1 and 27.
  const std::uint64_t x_step = 1;
  row_points_.reset(3 * keys_.size());
  for (const auto key : keys_)
    if (key != kNoCell) {
      row_points_.add(key - x_step);
      row_points_.add(key);
      row_points_.add(key + x_step);
    }

  // Key offsets from the block's lowest row (one cell below the centre in y and z) to its 9 rows;
  // cell numbers are >= 1, so that row's key never underflows.
  std::array<std::uint64_t, 9> row_offsets;
  std::size_t n = 0;
  for (std::uint64_t dz = 0; dz < 3; ++dz)
    for (std::uint64_t dy = 0; dy < 3; ++dy)
      row_offsets[n++] = (dy << kAxisBits) | (dz << (2 * kAxisBits));
  const std::uint64_t centre = row_offsets[4];

  indices.reserve(keys_.size());
  for (std::size_t s = 0; s < keys_.size(); ++s) {
    bool keep = false;
    if (keys_[s] != kNoCell) {
      std::uint32_t block_points = 0;
      for (const auto offset : row_offsets)
        block_points += row_points_.count(keys_[s] - centre + offset);
      // Non-finite points go in either mode.
      keep = (block_points >= parameters_.min_block_points) != this->negative_;
    }
    if (keep)
      indices.push_back((*this->indices_)[s]);
    else if (this->extract_removed_indices_)
      this->removed_indices_->push_back((*this->indices_)[s]);
  }
}

}  // namespace pcl_grasp
