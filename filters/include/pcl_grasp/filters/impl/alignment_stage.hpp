#pragma once

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/filters/alignment_stage.h>

namespace pcl_grasp
{
template <typename PointT, typename AlignmentT>
AlignmentStage<PointT, AlignmentT>::AlignmentStage(const std::string& name,
                                                   const std::shared_ptr<AlignmentT>& alignment)
  : name_(name), alignment_(alignment)
{
  if (name_.empty())
    throw ParameterError("AlignmentStage: the stage name is empty");
  if (!alignment_)
    throw ParameterError(name_ + ": no alignment given");
}

template <typename PointT, typename AlignmentT>
void
AlignmentStage<PointT, AlignmentT>::apply(const typename PointCloud::ConstPtr& input,
                                          PointCloud& output)
{
  if (!input)
    throw InputError(name_ + ": no input cloud");
  alignment_->setInputCloud(input);
  try {
    alignment_->filter(output);
  }
  catch (const InputError& e) {
    alignment_->setInputCloud(typename PointCloud::ConstPtr());
    throw InputError(name_ + ": " + e.what());
  }
  alignment_->setInputCloud(typename PointCloud::ConstPtr());
}

}  // namespace pcl_grasp
