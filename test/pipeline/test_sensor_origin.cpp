#include <pcl_grasp/pipeline/sensor_origin.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using pcl_grasp::chooseSensorOrigin;
using pcl_grasp::SensorOriginPolicy;
using pcl_grasp::SensorOriginSource;

TEST(SensorOrigin, TheFilesCameraUnlessZeroOrIgnored)
{
  const Eigen::Vector3f in_file(-0.5f, 0.f, 0.6f);
  const auto chosen = chooseSensorOrigin({}, in_file, 0.001);
  ASSERT_TRUE(chosen.origin.has_value());
  EXPECT_EQ(*chosen.origin, in_file);  // already in metres: the loader scaled it
  EXPECT_EQ(chosen.source, SensorOriginSource::file);

  EXPECT_FALSE(chooseSensorOrigin({}, Eigen::Vector3f::Zero(), 1.0).origin.has_value());
  EXPECT_EQ(chooseSensorOrigin({}, Eigen::Vector3f::Zero(), 1.0).source, SensorOriginSource::none);
  const Eigen::Vector3f nan(std::numeric_limits<float>::quiet_NaN(), 0.f, 1.f);
  EXPECT_FALSE(chooseSensorOrigin({}, nan, 1.0).origin.has_value());
  SensorOriginPolicy ignore;
  ignore.ignore_file = true;
  EXPECT_FALSE(chooseSensorOrigin(ignore, in_file, 1.0).origin.has_value());
  EXPECT_EQ(chooseSensorOrigin(ignore, in_file, 1.0).source, SensorOriginSource::none);
}

TEST(SensorOrigin, AGivenCameraIsInTheFilesUnitsAndWins)
{
  SensorOriginPolicy given;
  given.given = Eigen::Vector3f(700.f, 0.f, 450.f);  // millimetres
  const auto chosen = chooseSensorOrigin(given, Eigen::Vector3f(-0.5f, 0.f, 0.6f), 0.001);
  ASSERT_TRUE(chosen.origin.has_value());
  EXPECT_TRUE(chosen.origin->isApprox(Eigen::Vector3f(0.7f, 0.f, 0.45f)));
  EXPECT_EQ(chosen.source, SensorOriginSource::option);
  EXPECT_STREQ(pcl_grasp::toString(SensorOriginSource::option), "option");
  EXPECT_STREQ(pcl_grasp::toString(SensorOriginSource::file), "file");
  EXPECT_STREQ(pcl_grasp::toString(SensorOriginSource::none), "none");
}
