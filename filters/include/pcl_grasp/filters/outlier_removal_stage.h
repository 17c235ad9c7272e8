#pragma once

#include <pcl_grasp/filters/pcl_filter_stage.h>

#include <memory>
#include <string>

namespace pcl_grasp
{
struct OutlierRemovalParameters
{
  int mean_k = 20;                ///< neighbours whose mean distance is a point's score; >= 1
  double stddev_multiplier = 2.0; ///< outlier if score > mean + this * stddev of scores; finite, >= 0
};

/** pcl::StatisticalOutlierRemoval as a stage (neighbours found with a k-d tree, also for organised
 * inputs, which are passed on flattened).
 *
 * With no more than mean_k points, PCL reads past the end of its neighbour arrays (scoring points
 * with stale distances), so such an input is an InputError here. */
template <typename PointT>
class OutlierRemovalStage : public PclFilterStage<PointT>
{
public:
  using Ptr = std::shared_ptr<OutlierRemovalStage<PointT>>;
  using ConstPtr = std::shared_ptr<const OutlierRemovalStage<PointT>>;
  using PointCloud = typename PclFilterStage<PointT>::PointCloud;

  /** Throws ParameterError, naming the stage and the parameter, for values out of range. */
  OutlierRemovalStage(const std::string& name, const OutlierRemovalParameters& parameters);

  const OutlierRemovalParameters& getParameters() const { return parameters_; }

protected:
  void checkInput(const PointCloud& input, const pcl::Indices& finite_indices) const override;
  bool requiresUnorganizedInput() const override { return true; }

private:
  static typename pcl::Filter<PointT>::Ptr makeFilter(const std::string& name,
                                                     const OutlierRemovalParameters& parameters);

  OutlierRemovalParameters parameters_;
};

}  // namespace pcl_grasp
