#pragma once

#include <pcl_grasp/filters/pcl_filter_stage.h>
#include <pcl_grasp/filters/voxel_neighbour_outlier_removal.h>

#include <memory>
#include <string>

namespace pcl_grasp
{
/** VoxelNeighbourOutlierRemoval as a stage (for pcl::PointXYZ and pcl::PointXYZRGB).
 *
 * An input with fewer finite points than min_block_points would lose every point, so it is an
 * InputError here, as for OutlierRemovalStage. */
template <typename PointT>
class VoxelNeighbourOutlierRemovalStage : public PclFilterStage<PointT>
{
public:
  using Ptr = std::shared_ptr<VoxelNeighbourOutlierRemovalStage<PointT>>;
  using ConstPtr = std::shared_ptr<const VoxelNeighbourOutlierRemovalStage<PointT>>;
  using PointCloud = typename PclFilterStage<PointT>::PointCloud;

  /** Throws ParameterError, naming the stage and the parameter, for values out of range. */
  VoxelNeighbourOutlierRemovalStage(const std::string& name,
                                    const VoxelNeighbourOutlierRemovalParameters& parameters);

  const VoxelNeighbourOutlierRemovalParameters& getParameters() const { return parameters_; }

  /** PclFilterStage::apply, with the filter's ParameterError (a cell size too small for the
   * input's extent) prefixed with the stage's name. */
  void apply(const typename PointCloud::ConstPtr& input, PointCloud& output) override;

protected:
  void checkInput(const PointCloud& input, const pcl::Indices& finite_indices) const override;

private:
  static typename pcl::Filter<PointT>::Ptr
  makeFilter(const std::string& name, const VoxelNeighbourOutlierRemovalParameters& parameters);

  VoxelNeighbourOutlierRemovalParameters parameters_;
};

}  // namespace pcl_grasp
