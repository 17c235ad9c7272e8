#pragma once

#include <pcl_grasp/filters/impl/cell_count_table.hpp>

#include <pcl/filters/filter_indices.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace pcl_grasp
{
/** Parameters of VoxelNeighbourOutlierRemoval. Outside the class template so that a configuration
 * reader can fill them without choosing a point type. */
struct VoxelNeighbourOutlierRemovalParameters
{
  /** Edge of the cubic cells (m); finite, > 0. Cell (i, j, k) holds the points with
   * floor(x / cell_size_m) = i, and so on. Set it to the leaf of the voxel grid that runs before,
   * so that a cell is one voxel. */
  float cell_size_m = 0.003f;
  /** A point is kept when the 3 x 3 x 3 cells centred on its own cell hold at least this many
   * points, the point itself included; >= 1 (1 keeps every finite point). After a voxel grid of the
   * same size a cell holds one point: a flat surface through the block fills at least 9 of its 27
   * cells, a straight line of cells 3 (along an axis) to 7 (diagonal), a lone speck 1. */
  unsigned int min_block_points = 5;
};

/** Removes the points that have few neighbours in the voxel grid's own neighbourhood: it hashes
 * every point to its cell, counts the points of each cell, and keeps a point when the 3 x 3 x 3
 * block of cells around its cell holds at least min_block_points points. It does the job of
 * pcl::StatisticalOutlierRemoval on a segmented object (flying pixels at depth edges and isolated
 * specks go, thin real structure such as a 5 mm handle tube stays) at a fraction of its cost: one
 * few look-ups per point in an open-addressing hash table instead of a k-d tree's k-nearest-neighbour search.
 *
 * The usual pcl::FilterIndices behaviour: only the points selected by setIndices are counted and
 * can be kept; setNegative keeps the removed points instead; getRemovedIndices (with
 * extract_removed_indices) lists the rest of the selection; setKeepOrganized writes the user filter
 * value over the removed points instead of dropping them. Points with a non-finite x, y or z count
 * for nobody and are removed in either mode (as in pcl::StatisticalOutlierRemoval).
 *
 * \code
 * pcl_grasp::VoxelNeighbourOutlierRemoval<pcl::PointXYZ> outliers;
 * outliers.setParameters({0.003f, 5});
 * outliers.setInputCloud(voxelised);
 * outliers.filter(cleaned);
 * \endcode */
template <typename PointT>
class VoxelNeighbourOutlierRemoval : public pcl::FilterIndices<PointT>
{
public:
  using Ptr = std::shared_ptr<VoxelNeighbourOutlierRemoval<PointT>>;
  using ConstPtr = std::shared_ptr<const VoxelNeighbourOutlierRemoval<PointT>>;
  using PointCloud = typename pcl::FilterIndices<PointT>::PointCloud;
  using Parameters = VoxelNeighbourOutlierRemovalParameters;

  explicit VoxelNeighbourOutlierRemoval(bool extract_removed_indices = false)
    : pcl::FilterIndices<PointT>(extract_removed_indices)
  {
    this->filter_name_ = "VoxelNeighbourOutlierRemoval";
  }

  /** Throws ParameterError, naming the parameter, for values out of range. */
  void setParameters(const Parameters& parameters);
  const Parameters& getParameters() const { return parameters_; }

  using pcl::FilterIndices<PointT>::getClassName;

protected:
  /** Throws ParameterError if the selection spans more than 2^21 - 3 cells along an axis (a cell
   * number must fit in 21 bits of the packed key). */
  void applyFilter(pcl::Indices& indices) override;
  using pcl::FilterIndices<PointT>::applyFilter;

private:
  /** Fills keys_: the cell key of each selected point, kNoCell for a non-finite one. */
  void computeCellKeys();

  static constexpr std::uint64_t kNoCell = detail::CellCountTable::kEmpty;

  Parameters parameters_;
  // Scratch kept between calls: a filter reused for a stream of clouds allocates little here.
  std::vector<std::uint64_t> keys_;
  detail::CellCountTable row_points_;
};

}  // namespace pcl_grasp
