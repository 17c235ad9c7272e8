#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/features/radial_profile_estimation.h>
#include <pcl_grasp/features/radial_profile_signature_estimator.h>
#include <pcl_grasp/features/signature_estimator.h>
#include <pcl_grasp/synthetic/primitives.h>

#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include "cloud_fixtures.h"

#include <cmath>
#include <limits>
#include <vector>

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Estimation = pcl_grasp::RadialProfileEstimation<pcl::PointXYZ>;
using Values = pcl::PointCloud<pcl::Histogram<Estimation::kSize>>;

namespace
{
using pcl_grasp_test::sample;

Values
profileOf(const Cloud::ConstPtr& cloud, Estimation* estimation = nullptr)
{
  Estimation local;
  Estimation& profile = estimation ? *estimation : local;
  profile.setInputCloud(cloud);
  Values values;
  profile.compute(values);
  return values;
}

/** Points on rings about the axis (x0, y0): rings[k] = (z, radius), n points each, over the arc
 * [0, arc) (radians). */
Cloud::Ptr
rings(const std::vector<std::pair<float, float>>& z_radius, int n, double arc, float x0 = 0.f,
      float y0 = 0.f)
{
  Cloud::Ptr cloud(new Cloud);
  for (const auto& [z, r] : z_radius)
    for (int i = 0; i < n; ++i) {
      const double a = arc * i / n;
      cloud->push_back({x0 + r * float(std::cos(a)), y0 + r * float(std::sin(a)), z});
    }
  return cloud;
}

}  // namespace

TEST(RadialProfileEstimation, ACylinderHasItsRadiusInEverySliceAndNoSpread)
{
  // Rings at the middle of each of the four slices of [0, 0.3]: every slice holds one ring.
  const auto cloud = rings({{0.f, 0.05f}, {0.1f, 0.05f}, {0.2f, 0.05f}, {0.3f, 0.05f}}, 90,
                           2 * M_PI, 0.02f, -0.01f);
  Estimation estimation;
  estimation.setParameters({0.0, 5, 4.0});
  const auto values = profileOf(cloud, &estimation);
  EXPECT_NEAR(estimation.getCentre().x(), 0.02, 1e-6);
  EXPECT_NEAR(estimation.getCentre().y(), -0.01, 1e-6);
  EXPECT_NEAR(estimation.getRadius(), 0.05, 1e-6);
  // Half the larger extent of the ring is its radius (x from -r to r).
  EXPECT_NEAR(values[0].histogram[0], 1.0, 1e-4);
  for (std::size_t k = 0; k < Estimation::kSlices; ++k) {
    EXPECT_NEAR(values[0].histogram[1 + k], 1.0, 1e-5) << k;
    EXPECT_NEAR(values[0].histogram[1 + Estimation::kSlices + k], 0.0, 1e-5) << k;
  }
}

TEST(RadialProfileEstimation, AHalfArcOfACylinderFindsItsAxis)
{
  // One side of a cylinder, as a camera sees it.
  Estimation estimation;
  estimation.setParameters({0.0, 5, 4.0});
  const auto values = profileOf(
      rings({{0.f, 0.04f}, {0.1f, 0.04f}, {0.2f, 0.04f}, {0.3f, 0.04f}}, 60, M_PI, 0.1f, 0.2f),
      &estimation);
  EXPECT_NEAR(estimation.getCentre().x(), 0.1, 1e-6);
  EXPECT_NEAR(estimation.getCentre().y(), 0.2, 1e-6);
  EXPECT_NEAR(estimation.getRadius(), 0.04, 1e-6);
  for (std::size_t k = 0; k < Estimation::kSlices; ++k) {
    EXPECT_NEAR(values[0].histogram[1 + k], 1.0, 1e-5) << k;
    EXPECT_NEAR(values[0].histogram[1 + Estimation::kSlices + k], 0.0, 1e-5) << k;
  }
}

TEST(RadialProfileEstimation, AFunnelGivesItsRadiiFromTheBottomUp)
{
  // Whole rings of radii 0.04, 0.03, 0.02, 0.01 about one axis: the circle fit's centre is that
  // axis, and each slice's median distance is its ring's radius.
  Estimation estimation;
  estimation.setParameters({0.0, 5, 4.0});
  const auto values = profileOf(
      rings({{0.f, 0.04f}, {0.1f, 0.03f}, {0.2f, 0.02f}, {0.3f, 0.01f}}, 72, 2 * M_PI),
      &estimation);
  EXPECT_NEAR(estimation.getCentre().norm(), 0.0, 1e-6);
  const double r = estimation.getRadius();
  const float expected[] = {0.04f, 0.03f, 0.02f, 0.01f};
  for (std::size_t k = 0; k < Estimation::kSlices; ++k) {
    EXPECT_NEAR(values[0].histogram[1 + k], expected[k] / r, 1e-4) << k;
    EXPECT_NEAR(values[0].histogram[1 + Estimation::kSlices + k], 0.0, 1e-5) << k;
  }
  // Half the larger extent is the widest ring's radius.
  EXPECT_NEAR(values[0].histogram[0], r / 0.04, 1e-4);
}

TEST(RadialProfileEstimation, AFlatFaceIsNoCircle)
{
  // Points on the plane y = 0 (one side of a box): collinear in (x, y).
  Cloud::Ptr cloud(new Cloud);
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      cloud->push_back({0.01f * i, 0.f, 0.01f * j});
  Estimation estimation;
  const auto values = profileOf(cloud, &estimation);
  EXPECT_TRUE(std::isinf(estimation.getRadius()));
  EXPECT_FLOAT_EQ(values[0].histogram[0], 4.f);
  for (std::size_t k = 1; k < Estimation::kSize; ++k)
    EXPECT_EQ(values[0].histogram[k], 0.f) << k;
}

TEST(RadialProfileEstimation, ABoxIsLessRoundThanACylinderAndABallBulges)
{
  const auto box = profileOf(sample(pcl_grasp::synthetic::makeBox(0.1f, 0.1f, 0.2f)));
  const auto cylinder = profileOf(sample(pcl_grasp::synthetic::makeCylinder(0.05f, 0.2f)));
  const auto ball = profileOf(sample(pcl_grasp::synthetic::makeSphere(0.05f)));
  // The middle slices: the end slices hold the caps' discs, whose points lie at every radius.
  const auto spread = [](const Values& v) {
    return v[0].histogram[2 + Estimation::kSlices] + v[0].histogram[3 + Estimation::kSlices];
  };
  EXPECT_GT(spread(box), 4.0 * spread(cylinder));
  // A ball's middle slices are wider than its lowest and highest.
  EXPECT_GT(ball[0].histogram[2], 1.2f * ball[0].histogram[1]);
  EXPECT_GT(ball[0].histogram[3], 1.2f * ball[0].histogram[4]);
  // A cylinder's are all alike.
  EXPECT_NEAR(cylinder[0].histogram[1], cylinder[0].histogram[3], 0.05);
}

TEST(RadialProfileEstimation, NonFinitePointsAreLeftOut)
{
  const auto cloud = rings({{0.f, 0.05f}, {0.1f, 0.05f}, {0.2f, 0.05f}, {0.3f, 0.05f}}, 40, 2 * M_PI);
  const auto clean = profileOf(cloud);
  Cloud::Ptr dirty(new Cloud(*cloud));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  dirty->push_back({nan, 0.f, 0.f});
  dirty->push_back({0.f, std::numeric_limits<float>::infinity(), 0.f});
  const auto values = profileOf(dirty);
  for (std::size_t k = 0; k < Estimation::kSize; ++k)
    EXPECT_EQ(values[0].histogram[k], clean[0].histogram[k]) << k;
}

TEST(RadialProfileEstimation, BadInputAndParametersAreErrors)
{
  Estimation estimation;
  Values values;
  EXPECT_THROW(estimation.compute(values), pcl_grasp::InputError);  // no input
  Cloud::Ptr few(new Cloud);
  for (int i = 0; i < 9; ++i)
    few->push_back({0.01f * i, 0.f, 0.01f * i});
  estimation.setInputCloud(few);
  EXPECT_THROW(estimation.compute(values), pcl_grasp::InputError);
  estimation.setInputCloud(rings({{0.1f, 0.05f}}, 30, 2 * M_PI));  // no height
  EXPECT_THROW(estimation.compute(values), pcl_grasp::InputError);
  EXPECT_THROW(estimation.setParameters({0.25, 5, 4.0}), pcl_grasp::ParameterError);
  EXPECT_THROW(estimation.setParameters({0.01, 0, 4.0}), pcl_grasp::ParameterError);
  EXPECT_THROW(estimation.setParameters({0.01, 5, 0.0}), pcl_grasp::ParameterError);
}

TEST(RadialProfileSignatureEstimator, IsRegisteredAsProfileAndConcatenatesWithOurs)
{
  const auto profile = pcl_grasp::makeSignatureEstimator("profile");
  ASSERT_EQ(profile->size(), Estimation::kSize);
  EXPECT_EQ(profile->entryNames().front(), "profile_radius_ratio");
  EXPECT_EQ(profile->entryNames().back(), "profile_spread_3");
  const auto both = pcl_grasp::makeSignatureEstimator("ours+profile");
  EXPECT_EQ(both->size(), 14 + Estimation::kSize);
  const auto cloud = rings({{0.f, 0.05f}, {0.1f, 0.05f}, {0.2f, 0.05f}, {0.3f, 0.05f}}, 90, 2 * M_PI);
  const auto direct = profileOf(cloud);
  const auto values = profile->compute(*cloud);
  for (std::size_t k = 0; k < Estimation::kSize; ++k)
    EXPECT_EQ(values[k], direct[0].histogram[k]) << k;
  EXPECT_NE(profile->configuration().find("profile trim_fraction=0.01"), std::string::npos);
}
