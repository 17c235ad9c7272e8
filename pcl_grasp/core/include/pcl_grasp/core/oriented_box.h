#pragma once

#include <Eigen/Core>

#include <array>

namespace pcl_grasp
{
/** A box in space: its centre, its axes (the columns of rotation) and half its size along each. */
struct OrientedBox
{
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();
  Eigen::Vector3f half_extents = Eigen::Vector3f::Zero();

  /** Corner k has the sign pattern (k & 1, k & 2, k & 4) along the three axes (set bit: +). */
  std::array<Eigen::Vector3f, 8>
  corners() const
  {
    std::array<Eigen::Vector3f, 8> out;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3f sign((k & 1) ? 1.f : -1.f, (k & 2) ? 1.f : -1.f, (k & 4) ? 1.f : -1.f);
      out[k] = centre + rotation * sign.cwiseProduct(half_extents);
    }
    return out;
  }

  /** True if the point lies inside or on the box. */
  bool
  contains(const Eigen::Vector3f& point) const
  {
    const Eigen::Vector3f local = rotation.transpose() * (point - centre);
    return (local.cwiseAbs().array() <= half_extents.array()).all();
  }
};

}  // namespace pcl_grasp
