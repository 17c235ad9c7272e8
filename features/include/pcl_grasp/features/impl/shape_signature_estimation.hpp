#pragma once

#include <pcl_grasp/errors.h>
#include <pcl_grasp/features/shape_signature_estimation.h>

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
template <typename Block, int N>
void
ShapeSignatureEstimation<PointInT>::runBlock(Block& block, ShapeSignature14& output, int offset)
{
  block.setInputCloud(this->input_);
  // Without user indices the block makes its own over the whole cloud, exactly as when run alone.
  if (this->fake_indices_)
    block.setIndices(pcl::IndicesPtr());
  else
    block.setIndices(this->indices_);
  pcl::PointCloud<pcl::Histogram<N>> values;
  block.compute(values);
  for (int i = 0; i < N; ++i)
    output.histogram[offset + i] = values[0].histogram[i];
}

template <typename PointInT>
void
ShapeSignatureEstimation<PointInT>::computeFeature(PointCloudOut& output)
{
  ShapeSignature14 signature;
  runBlock<AxisRatioEstimation<PointInT>, 3>(axis_ratio_, signature, 0);
  runBlock<TaperEstimation<PointInT>, 6>(taper_, signature, 3);
  runBlock<ProjectedCircleFit<PointInT>, 2>(circle_, signature, 9);
  runBlock<ProjectedRectangleFit<PointInT>, 2>(rectangle_, signature, 11);
  if (parameters_.handle == HandleMethod::hough)
    runBlock<HoughHandleEstimation<PointInT>, 1>(hough_handle_, signature, 13);
  else
    runBlock<CylinderHandleEstimation<PointInT>, 1>(cylinder_handle_, signature, 13);
  this->makeSinglePoint(output);
  output[0] = signature;
}

}  // namespace pcl_grasp
