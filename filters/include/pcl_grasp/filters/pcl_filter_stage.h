#pragma once

#include <pcl_grasp/filters/filter_stage.h>

#include <pcl/filters/filter.h>
#include <pcl/types.h>

#include <memory>
#include <string>

namespace pcl_grasp
{
/** Runs any pcl::Filter as a FilterStage.
 *
 * The stage gives the filter its input and, as indices, the input's points with finite x, y and z,
 * so that every stage drops non-finite points whatever the wrapped filter would do with them (PCL's
 * StatisticalOutlierRemoval, for one, keeps them) and whether or not the cloud is marked dense
 * (unless the filter is set to keep the cloud organised, which PCL does by writing NaN points). The
 * output's is_dense is true when all its points are finite. An input without finite points gives an
 * empty output without running the filter. Indices set on the filter beforehand are replaced. */
template <typename PointT>
class PclFilterStage : public FilterStage<PointT>
{
public:
  using Ptr = std::shared_ptr<PclFilterStage<PointT>>;
  using ConstPtr = std::shared_ptr<const PclFilterStage<PointT>>;
  using PointCloud = typename FilterStage<PointT>::PointCloud;
  using FilterPtr = typename pcl::Filter<PointT>::Ptr;

  /** Throws ParameterError for an empty name or a null filter. */
  PclFilterStage(const std::string& name, const FilterPtr& filter);

  std::string name() const override { return name_; }
  void apply(const typename PointCloud::ConstPtr& input, PointCloud& output) override;

  const FilterPtr& getFilter() const { return filter_; }

protected:
  /** Called before the filter runs, with the finite points' indices (never empty); throws if the
   * filter cannot process them. */
  virtual void checkInput(const PointCloud& input, const pcl::Indices& finite_indices) const;
  /** True if the filter must see an unorganised cloud (height 1); an organised input is then
   * copied, same point order, so that PCL does not switch to an organised-neighbour search. */
  virtual bool requiresUnorganizedInput() const { return false; }

private:
  std::string name_;
  FilterPtr filter_;
  /** The finite points' indices, kept for the next call unless the filter still holds them. */
  pcl::IndicesPtr finite_;
};

}  // namespace pcl_grasp
