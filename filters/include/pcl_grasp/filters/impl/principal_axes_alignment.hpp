#pragma once

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/filters/impl/alignment_utils.hpp>
#include <pcl_grasp/filters/principal_axes_alignment.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <string>

namespace pcl_grasp
{
template <typename PointT>
void
PrincipalAxesAlignment<PointT>::filter(PointCloud& output)
{
  if (!this->input_)
    throw InputError(getClassName() + ": no input cloud set");
  pcl::Filter<PointT>::filter(output);
}

template <typename PointT>
void
PrincipalAxesAlignment<PointT>::applyFilter(PointCloud& output)
{
  detail::FinitePoints finite = detail::collectFinitePoints(*this->input_, *this->indices_,
                                                            getClassName());
  std::vector<Eigen::Vector3d>& points = finite.points;
  const double n = static_cast<double>(points.size());

  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : points)
    centroid += p;
  centroid /= n;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const auto& p : points) {
    const Eigen::Vector3d d = p - centroid;
    covariance += d * d.transpose();
  }
  covariance /= n;

  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  // Eigenvalues ascend: column 2 is the major axis, column 0 the minor one.
  auto positiveSkew = [&](Eigen::Vector3d axis) {
    double skew = 0.0;
    for (const auto& p : points) {
      const double d = axis.dot(p - centroid);
      skew += d * d * d;
    }
    return skew < 0.0 ? Eigen::Vector3d(-axis) : axis;
  };
  const Eigen::Vector3d x_axis = positiveSkew(solver.eigenvectors().col(2));
  const Eigen::Vector3d z_axis = positiveSkew(solver.eigenvectors().col(0));
  const Eigen::Vector3d y_axis = z_axis.cross(x_axis);

  Eigen::Matrix3d rotation;
  rotation.row(0) = x_axis.transpose();
  rotation.row(1) = y_axis.transpose();
  rotation.row(2) = z_axis.transpose();
  const Eigen::Vector3d shift = rotation * centroid;
  for (auto& p : points)
    p = rotation * p - shift;

  transform_ = detail::makeTransform(rotation, shift);
  eigenvalues_ = solver.eigenvalues().reverse().cast<float>();
  if (this->extract_removed_indices_)
    *this->removed_indices_ = finite.non_finite;
  else
    this->removed_indices_->clear();
  detail::writeAlignedPoints(*this->input_, finite.indices, points, rotation, output);
}

}  // namespace pcl_grasp
