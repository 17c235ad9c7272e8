#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/filters/kinect_depth_noise.h>
#include <pcl_grasp/filters/virtual_scanner.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using pcl_grasp::KinectDepthNoise;

namespace
{
KinectDepthNoise::Parameters
only(float axial, float lateral, float step)
{
  KinectDepthNoise::Parameters p;
  p.axial_scale = axial;
  p.lateral_sigma_px = lateral;
  p.disparity_step_px = step;
  return p;
}
}  // namespace

TEST(KinectDepthNoise, NoNoiseLeavesThePointAsItIs)
{
  KinectDepthNoise noise(only(0.f, 0.f, 0.f), 1);
  const Eigen::Vector3d p(0.1, -0.05, 1.2);
  EXPECT_EQ(noise.apply(p), p);
}

TEST(KinectDepthNoise, AxialNoiseMovesAlongTheRayWithTheModelsSigma)
{
  KinectDepthNoise noise(only(2.f, 0.f, 0.f), 7);
  const Eigen::Vector3d p(0.2, 0.1, 1.5);
  const int n = 20000;
  double sum = 0.0, sum_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d q = noise.apply(p);
    EXPECT_NEAR(q.normalized().dot(p.normalized()), 1.0, 1e-12);  // on the ray
    sum += q.z() - p.z();
    sum_sq += (q.z() - p.z()) * (q.z() - p.z());
  }
  const double sigma = 2.0 * pcl_grasp::VirtualScanner::noiseSigma(1.5f);
  EXPECT_NEAR(sum / n, 0.0, 4.0 * sigma / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum_sq / n), sigma, 0.03 * sigma);
}

TEST(KinectDepthNoise, LateralJitterIsPixelsAtTheDepth)
{
  KinectDepthNoise noise(only(0.f, 1.f, 0.f), 3);
  const Eigen::Vector3d p(0.0, 0.0, 1.05);
  const int n = 20000;
  double sum_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d q = noise.apply(p);
    EXPECT_EQ(q.z(), p.z());
    sum_sq += q.x() * q.x();
  }
  const double sigma = 1.05 / 525.0;
  EXPECT_NEAR(std::sqrt(sum_sq / n), sigma, 0.03 * sigma);
}

TEST(KinectDepthNoise, QuantisationPutsDepthOnDisparitySteps)
{
  KinectDepthNoise noise(only(0.f, 0.f, 0.125f), 0);
  const double fb = 525.0 * static_cast<double>(0.075f);  // the parameters are floats
  for (double z = 0.5; z < 3.0; z += 0.0371) {
    const Eigen::Vector3d q = noise.apply(Eigen::Vector3d(0.1, 0.0, z));
    const double steps = fb / q.z() / 0.125;
    EXPECT_NEAR(steps, std::round(steps), 1e-9);
    // Rounding the disparity moves depth by at most half a step, z^2 / (f b) / 16.
    EXPECT_LE(std::abs(q.z() - z), z * z / fb * 0.0625 * 1.001);
  }
}

TEST(KinectDepthNoise, SameSeedSameNoise)
{
  KinectDepthNoise a(only(1.f, 0.5f, 0.125f), 42), b(only(1.f, 0.5f, 0.125f), 42),
      c(only(1.f, 0.5f, 0.125f), 43);
  const Eigen::Vector3d p(0.1, 0.2, 0.9);
  const Eigen::Vector3d qa = a.apply(p);
  EXPECT_EQ(qa, b.apply(p));
  EXPECT_NE(qa, c.apply(p));
}

TEST(KinectDepthNoise, RejectsBadParametersAndPointsBehindTheCamera)
{
  EXPECT_THROW(KinectDepthNoise(only(-1.f, 0.f, 0.f)), pcl_grasp::ParameterError);
  EXPECT_THROW(KinectDepthNoise(only(0.f, std::nanf(""), 0.f)), pcl_grasp::ParameterError);
  EXPECT_THROW(KinectDepthNoise(only(0.f, 0.f, -0.1f)), pcl_grasp::ParameterError);
  KinectDepthNoise::Parameters p;
  p.focal_px = 0.f;
  EXPECT_THROW(KinectDepthNoise{p}, pcl_grasp::ParameterError);
  KinectDepthNoise noise;
  EXPECT_FALSE(noise.apply(Eigen::Vector3d(0.0, 0.0, -1.0)).allFinite());
}
