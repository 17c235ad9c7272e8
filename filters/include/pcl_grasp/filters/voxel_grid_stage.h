#pragma once

#include <pcl_grasp/filters/pcl_filter_stage.h>

#include <pcl/filters/voxel_grid.h>

#include <memory>
#include <string>

namespace pcl_grasp
{
struct VoxelGridParameters
{
  float leaf_size_m = 0.003f;             ///< edge of the cubic voxels (m); finite, > 0
  unsigned int min_points_per_voxel = 1;  ///< voxels with fewer points give no output point; >= 1
};

/** pcl::VoxelGrid as a stage: each occupied voxel becomes the centroid of its points (of all
 * fields, so normals are averaged, not renormalised).
 *
 * PCL's voxel grid numbers voxels with 32-bit integers and, when the input's extent over the leaf
 * size needs more, warns and returns the input unfiltered. This stage throws ParameterError naming
 * leaf_size_m instead. */
template <typename PointT>
class VoxelGridStage : public PclFilterStage<PointT>
{
public:
  using Ptr = std::shared_ptr<VoxelGridStage<PointT>>;
  using ConstPtr = std::shared_ptr<const VoxelGridStage<PointT>>;
  using PointCloud = typename PclFilterStage<PointT>::PointCloud;

  /** Throws ParameterError, naming the stage and the parameter, for values out of range. */
  VoxelGridStage(const std::string& name, const VoxelGridParameters& parameters);

  const VoxelGridParameters& getParameters() const { return parameters_; }

protected:
  void checkInput(const PointCloud& input, const pcl::Indices& finite_indices) const override;

private:
  static typename pcl::Filter<PointT>::Ptr makeFilter(const std::string& name,
                                                     const VoxelGridParameters& parameters);

  VoxelGridParameters parameters_;
};

}  // namespace pcl_grasp
