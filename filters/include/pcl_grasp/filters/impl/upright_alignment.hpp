#pragma once

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/filters/impl/alignment_utils.hpp>
#include <pcl_grasp/filters/upright_alignment.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace pcl_grasp
{
template <typename PointT>
void
UprightAlignment<PointT>::setParameters(const Parameters& parameters)
{
  const Eigen::Vector3d up = parameters.up.cast<double>();
  if (!up.allFinite() || !(up.norm() > 0.0)) {
    std::ostringstream message;
    message << getClassName() << ": parameter up must be finite and non-zero, got ("
            << parameters.up.x() << ", " << parameters.up.y() << ", " << parameters.up.z() << ")";
    throw ParameterError(message.str());
  }
  parameters_ = parameters;
}

template <typename PointT>
void
UprightAlignment<PointT>::filter(PointCloud& output)
{
  if (!this->input_)
    throw InputError(getClassName() + ": no input cloud set");
  pcl::Filter<PointT>::filter(output);
}

template <typename PointT>
Eigen::Matrix3d
UprightAlignment<PointT>::rotationUpToZ(const Eigen::Vector3d& up)
{
  const Eigen::Vector3d u = up.normalized();
  // FromTwoVectors picks an arbitrary axis when the vectors are opposite; fix it to X so that
  // up = -Z always turns the object over the same way.
  if (u.z() < -1.0 + Eigen::NumTraits<double>::dummy_precision())
    return Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return Eigen::Quaterniond::FromTwoVectors(u, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

template <typename PointT>
Eigen::Matrix3d
UprightAlignment<PointT>::yawToPrincipalAxis(const std::vector<Eigen::Vector3d>& points)
{
  const double n = static_cast<double>(points.size());
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points)
    mean += p.head<2>();
  mean /= n;
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  for (const auto& p : points) {
    const Eigen::Vector2d d = p.head<2>() - mean;
    covariance += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(covariance / n);
  const Eigen::Vector2d major = solver.eigenvectors().col(1);  // eigenvalues ascend

  // Rows of the yaw rotation: the major axis becomes X, its left normal Y.
  double skew = 0.0;
  for (const auto& p : points) {
    const double d = major.dot(p.head<2>() - mean);
    skew += d * d * d;  // std::pow(d, 3) was a third of the alignment's time; only the sign is used
  }
  const Eigen::Vector2d x_axis = skew < 0.0 ? Eigen::Vector2d(-major) : major;
  Eigen::Matrix3d yaw = Eigen::Matrix3d::Identity();
  yaw.row(0) << x_axis.x(), x_axis.y(), 0.0;
  yaw.row(1) << -x_axis.y(), x_axis.x(), 0.0;
  return yaw;
}

template <typename PointT>
void
UprightAlignment<PointT>::applyFilter(PointCloud& output)
{
  detail::FinitePoints& finite = finite_;
  detail::collectFinitePoints(*this->input_, *this->indices_, getClassName(), finite);

  Eigen::Matrix3d rotation = rotationUpToZ(parameters_.up.cast<double>());
  std::vector<Eigen::Vector3d>& aligned = finite.points;
  if (parameters_.normalize_yaw) {
    std::vector<Eigen::Vector3d>& upright = upright_;
    upright.resize(aligned.size());
    for (std::size_t i = 0; i < aligned.size(); ++i)
      upright[i] = rotation * aligned[i];
    rotation = yawToPrincipalAxis(upright) * rotation;
  }
  for (auto& p : aligned)
    p = rotation * p;

  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& p : aligned) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
    sum += p;
  }
  Eigen::Vector3d shift;
  if (parameters_.centre == Parameters::Centre::bounding_box)
    shift.head<2>() = 0.5 * (lo.head<2>() + hi.head<2>());
  else
    shift.head<2>() = sum.head<2>() / static_cast<double>(aligned.size());
  shift.z() = lo.z();
  for (auto& p : aligned)
    p -= shift;

  transform_ = detail::makeTransform(rotation, shift);
  if (this->extract_removed_indices_)
    *this->removed_indices_ = finite.non_finite;
  else
    this->removed_indices_->clear();
  detail::writeAlignedPoints(*this->input_, finite.indices, aligned, rotation, output);
}

}  // namespace pcl_grasp
