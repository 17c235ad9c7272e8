#pragma once

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/filters/pcl_filter_stage.h>

#include <pcl/common/point_tests.h>

#include <cstdint>
#include <memory>

namespace pcl_grasp
{
template <typename PointT>
PclFilterStage<PointT>::PclFilterStage(const std::string& name, const FilterPtr& filter)
  : name_(name), filter_(filter)
{
  if (name_.empty())
    throw ParameterError("PclFilterStage: the stage name is empty");
  if (!filter_)
    throw ParameterError(name_ + ": no filter given");
}

template <typename PointT>
void
PclFilterStage<PointT>::checkInput(const PointCloud&, const pcl::Indices&) const
{
}

template <typename PointT>
void
PclFilterStage<PointT>::apply(const typename PointCloud::ConstPtr& input, PointCloud& output)
{
  if (!input)
    throw InputError(name_ + ": no input cloud");
  // Reused: allocating it afresh at every call faulted its pages in afresh too.
  if (!finite_ || finite_.use_count() != 1)
    finite_ = std::make_shared<pcl::Indices>();
  const pcl::IndicesPtr& finite = finite_;
  finite->clear();
  finite->reserve(input->size());
  for (std::size_t i = 0; i < input->size(); ++i)
    if (pcl::isXYZFinite((*input)[i]))
      finite->push_back(static_cast<pcl::index_t>(i));

  if (finite->empty()) {
    const auto header = input->header;
    output.clear();
    output.header = header;
    output.is_dense = true;
    return;
  }
  checkInput(*input, *finite);

  // PCL trusts is_dense to skip its own finiteness checks (in the k-d tree, for one), so a cloud
  // that wrongly claims to be dense is passed on as a copy that does not.
  typename PointCloud::ConstPtr cloud = input;
  const bool lies_dense = input->is_dense && finite->size() != input->size();
  const bool flatten = requiresUnorganizedInput() && input->isOrganized();
  if (lies_dense || flatten) {
    auto copy = std::make_shared<PointCloud>(*input);
    copy->is_dense = copy->is_dense && !lies_dense;
    if (flatten) {
      copy->width = static_cast<std::uint32_t>(copy->size());
      copy->height = 1;
    }
    cloud = copy;
  }

  // Release the cloud once done, even on an exception, rather than keep it alive in the filter.
  struct Release
  {
    pcl::Filter<PointT>& filter;
    ~Release()
    {
      filter.setInputCloud(typename PointCloud::ConstPtr());
      filter.setIndices(pcl::IndicesPtr());
    }
  } release{*filter_};
  filter_->setInputCloud(cloud);
  filter_->setIndices(finite);
  filter_->filter(output);
  if (!output.is_dense) {
    bool all_finite = true;
    for (const auto& p : output)
      all_finite = all_finite && pcl::isXYZFinite(p);
    output.is_dense = all_finite;
  }
}

}  // namespace pcl_grasp
