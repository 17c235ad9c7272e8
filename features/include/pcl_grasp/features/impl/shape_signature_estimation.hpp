#pragma once

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/features/shape_signature_estimation.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>

// The blocks' member functions come from their own explicit instantiations (PointXYZ,
// PointXYZRGB, PointNormal); for another point type include their impl/*.hpp as well.

namespace pcl_grasp
{
template <typename PointInT>
ShapeSignatureEstimation<PointInT>::ShapeSignatureEstimation()
  : GlobalShapeFeature<PointInT, ShapeSignature14>("ShapeSignatureEstimation")
{
  setParameters(parameters_);
}

template <typename PointInT>
void
ShapeSignatureEstimation<PointInT>::setParameters(const Parameters& parameters)
{
  if (parameters.handle != HandleMethod::cylinder && parameters.handle != HandleMethod::hough)
    throw ParameterError(this->getClassName() +
                         ": parameter handle must be cylinder or hough, got " +
                         std::to_string(static_cast<int>(parameters.handle)));
  // Validate on fresh blocks first, so that a bad field leaves every block as it was.
  AxisRatioEstimation<PointInT>().setParameters(parameters.axis_ratio);
  TaperEstimation<PointInT>().setParameters(parameters.taper);
  ProjectedCircleFit<PointInT>().setParameters(parameters.circle);
  ProjectedRectangleFit<PointInT>().setParameters(parameters.rectangle);
  CylinderHandleEstimation<PointInT>().setParameters(parameters.cylinder_handle);
  HoughHandleEstimation<PointInT>().setParameters(parameters.hough_handle);

  axis_ratio_.setParameters(parameters.axis_ratio);
  taper_.setParameters(parameters.taper);
  circle_.setParameters(parameters.circle);
  rectangle_.setParameters(parameters.rectangle);
  cylinder_handle_.setParameters(parameters.cylinder_handle);
  hough_handle_.setParameters(parameters.hough_handle);
  parameters_ = parameters;
}

template <typename PointInT>
template <typename Block>
void
ShapeSignatureEstimation<PointInT>::attach(Block& block) const
{
  block.setInputCloud(this->input_);
  // Without user indices the block makes its own over the whole cloud, exactly as when run alone.
  if (this->fake_indices_)
    block.setIndices(pcl::IndicesPtr());
  else
    block.setIndices(this->indices_);
}

template <typename PointInT>
template <typename Block, int N>
void
ShapeSignatureEstimation<PointInT>::runBlock(Block& block, ShapeSignature14& output, int offset)
{
  attach(block);
  pcl::PointCloud<pcl::Histogram<N>> values;
  block.compute(values);
  for (int i = 0; i < N; ++i)
    output.histogram[offset + i] = values[0].histogram[i];
}

template <typename PointInT>
void
ShapeSignatureEstimation<PointInT>::computeFeature(PointCloudOut& output)
{
  // The blocks get the finite points converted once, the rectangle fit the circle fit's ends when
  // both cut them alike; every block checks its own minimum and runs in the order of the entries,
  // so values and errors are those of the blocks run alone.
  points_.clear();
  point_indices_.clear();
  points_.reserve(this->indices_->size());
  point_indices_.reserve(this->indices_->size());
  for (const auto index : *this->indices_) {
    const PointInT& p = (*this->input_)[index];
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) {
      points_.emplace_back(p.x, p.y, p.z);
      point_indices_.push_back(index);
    }
  }
  ShapeSignature14 signature;
  const auto store = [&signature](const auto& block_output, int offset) {
    const auto& h = block_output[0].histogram;
    std::copy(std::begin(h), std::end(h), signature.histogram + offset);
  };
  {
    attach(axis_ratio_);
    pcl::PointCloud<pcl::Histogram<3>> values;
    axis_ratio_.computeFromPoints(points_, values);
    store(values, 0);
  }
  {
    attach(taper_);
    pcl::PointCloud<pcl::Histogram<6>> values;
    taper_.computeFromPoints(points_, values);
    store(values, 3);
  }
  const std::size_t min_ends = static_cast<std::size_t>(parameters_.circle.ends.min_slice_points);
  {
    attach(circle_);
    circle_.requireFinitePoints(points_.size(), min_ends);
    pcl::PointCloud<pcl::Histogram<2>> values;
    circle_.computeFromEnds(
        points_.size(),
        extractProjectedEnds(points_, parameters_.circle.ends, circle_.getClassName()), values);
    store(values, 9);
  }
  {
    attach(rectangle_);
    pcl::PointCloud<pcl::Histogram<2>> values;
    const EndSliceParameters& a = parameters_.circle.ends;
    const EndSliceParameters& b = parameters_.rectangle.ends;
    if (a.slice_fraction == b.slice_fraction && a.max_slice_fraction == b.max_slice_fraction &&
        a.min_slice_points == b.min_slice_points && a.outline_sectors == b.outline_sectors &&
        a.outline_tolerance == b.outline_tolerance) {
      rectangle_.computeFromEnds(points_.size(), circle_.getEnds(), values);
    }
    else {
      rectangle_.requireFinitePoints(points_.size(), static_cast<std::size_t>(b.min_slice_points));
      rectangle_.computeFromEnds(
          points_.size(), extractProjectedEnds(points_, b, rectangle_.getClassName()), values);
    }
    store(values, 11);
  }
  if (parameters_.handle == HandleMethod::hough)
    runBlock<HoughHandleEstimation<PointInT>, 1>(hough_handle_, signature, 13);
  else {
    attach(cylinder_handle_);
    pcl::PointCloud<pcl::Histogram<1>> values;
    cylinder_handle_.computeFromPoints(points_, point_indices_, values);
    store(values, 13);
  }
  this->makeSinglePoint(output);
  output[0] = signature;
}

}  // namespace pcl_grasp
