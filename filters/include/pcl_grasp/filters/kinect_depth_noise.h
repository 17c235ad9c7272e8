#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <random>

namespace pcl_grasp
{
/** Parameters of KinectDepthNoise (outside the class so that it can default them). */
struct KinectDepthNoiseParameters
{
  float axial_scale = 1.f;         ///< multiple of VirtualScanner::noiseSigma(z); >= 0, 0: none
  float lateral_sigma_px = 0.f;    ///< lateral jitter, pixels; >= 0, 0: none
  float disparity_step_px = 0.f;   ///< disparity quantisation step, pixels; >= 0, 0: none
  float focal_px = 525.f;          ///< focal length of the disparity and jitter, pixels; > 0
  float baseline_m = 0.075f;       ///< projector-camera baseline, metres; > 0
};

/** Kinect-like measurement noise for points in a camera's optical frame (x right, y down, z
 * forward, metres), for renderers that produce points rather than pixels.
 *
 * In order: lateral jitter (Gaussian in x and y, lateral_sigma_px pixels at the point's depth),
 * axial noise along the point's ray with the sigma of VirtualScanner::noiseSigma(z) times
 * axial_scale (Nguyen et al. 2012), then quantisation of the depth to steps of disparity_step_px
 * in the disparity f b / z of a structured-light camera (the Kinect reports 1/8 pixel). Axial noise
 * and quantisation move the point along its ray, as a depth camera's back-projection does. Normal
 * deviates use Box-Muller on std::mt19937, so a seed gives the same noise on every standard
 * library. */
class KinectDepthNoise
{
public:
  using Parameters = KinectDepthNoiseParameters;


  /** Throws ParameterError naming the field for a negative or non-finite value. */
  explicit KinectDepthNoise(const Parameters& parameters = Parameters(), std::uint32_t seed = 0);

  /** The noisy measurement of camera_point (camera frame); NaN when the noise leaves it at or
   * behind the camera plane (only reachable for depths of a few millimetres). camera_point.z()
   * must be > 0. */
  Eigen::Vector3d apply(const Eigen::Vector3d& camera_point);

  const Parameters& getParameters() const { return parameters_; }
  static const char* getClassName() { return "KinectDepthNoise"; }

private:
  double gaussian();

  Parameters parameters_;
  std::mt19937 engine_;
};

}  // namespace pcl_grasp
