#pragma once

// The generated mug's handle centre line, from makeMug's construction: an arc of radius
// handle_major_radius centred on the outer wall at handle_height, in the vertical plane at
// handle_angle_rad, spanning a half circle (plus the overshoot into the wall) bulging outwards.

#include <pcl_grasp/synthetic/household_objects.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl_grasp_test
{
/** Distance of p (generator frame) from the handle's centre line, by a dense walk along it. */
inline double
distanceFromHandleCentreLine(const pcl_grasp::synthetic::MugParameters& mug,
                             const Eigen::Vector3f& p)
{
  const double c = std::cos(mug.handle_angle_rad), s = std::sin(mug.handle_angle_rad);
  double best = std::numeric_limits<double>::infinity();
  const int steps = 20000;
  for (int i = 0; i <= steps; ++i) {
    const double t = -0.5 * M_PI + M_PI * i / steps;
    const double radial = mug.radius + mug.handle_major_radius * std::cos(t);
    const Eigen::Vector3d q(radial * c, radial * s,
                            mug.handle_height + mug.handle_major_radius * std::sin(t));
    best = std::min(best, (q - p.cast<double>()).norm());
  }
  return best;
}

}  // namespace pcl_grasp_test
