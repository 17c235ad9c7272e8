#pragma once

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/filters/impl/pcl_filter_stage.hpp>
#include <pcl_grasp/filters/outlier_removal_stage.h>

#include <pcl/filters/statistical_outlier_removal.h>

#include <cmath>
#include <sstream>

namespace pcl_grasp
{
template <typename PointT>
typename pcl::Filter<PointT>::Ptr
OutlierRemovalStage<PointT>::makeFilter(const std::string& name,
                                        const OutlierRemovalParameters& parameters)
{
  if (parameters.mean_k < 1)
    throw ParameterError(name + ": mean_k must be >= 1, got " + std::to_string(parameters.mean_k));
  if (!(parameters.stddev_multiplier >= 0.0) || !std::isfinite(parameters.stddev_multiplier)) {
    std::ostringstream message;
    message << name << ": stddev_multiplier must be finite and >= 0, got "
            << parameters.stddev_multiplier;
    throw ParameterError(message.str());
  }
  auto filter = std::make_shared<pcl::StatisticalOutlierRemoval<PointT>>();
  filter->setMeanK(parameters.mean_k);
  filter->setStddevMulThresh(parameters.stddev_multiplier);
  return filter;
}

template <typename PointT>
OutlierRemovalStage<PointT>::OutlierRemovalStage(const std::string& name,
                                                 const OutlierRemovalParameters& parameters)
  : PclFilterStage<PointT>(name, makeFilter(name, parameters)), parameters_(parameters)
{
}

template <typename PointT>
void
OutlierRemovalStage<PointT>::checkInput(const PointCloud&, const pcl::Indices& finite_indices) const
{
  // The k-d tree holds exactly the finite points, and each query finds itself plus mean_k others.
  if (finite_indices.size() <= static_cast<std::size_t>(parameters_.mean_k))
    throw InputError(this->name() + ": needs more than mean_k = " +
                     std::to_string(parameters_.mean_k) + " points with finite coordinates, got " +
                     std::to_string(finite_indices.size()));
}

}  // namespace pcl_grasp
