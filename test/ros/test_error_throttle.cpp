#include <pcl_grasp_ros/error_throttle.h>

#include <gtest/gtest.h>

namespace
{
using pcl_grasp_ros::ErrorThrottle;

TEST(ErrorThrottle, OneLinePerKindPerPeriodWithTheCountHeldBack)
{
  ErrorThrottle throttle(5.0);
  std::size_t suppressed = 99;
  EXPECT_TRUE(throttle.admit("fields", 100.0, suppressed));
  EXPECT_EQ(suppressed, 0u);
  EXPECT_FALSE(throttle.admit("fields", 101.0, suppressed));
  EXPECT_FALSE(throttle.admit("fields", 104.9, suppressed));
  // Another kind is not hidden behind the first.
  EXPECT_TRUE(throttle.admit("frame", 102.0, suppressed));
  EXPECT_EQ(suppressed, 0u);
  EXPECT_TRUE(throttle.admit("fields", 105.0, suppressed));
  EXPECT_EQ(suppressed, 2u);
  EXPECT_FALSE(throttle.admit("fields", 109.0, suppressed));
  EXPECT_TRUE(throttle.admit("fields", 110.5, suppressed));
  EXPECT_EQ(suppressed, 1u);
}

TEST(ErrorThrottle, ZeroPeriodLogsEveryProblem)
{
  ErrorThrottle throttle(0.0);
  std::size_t suppressed = 0;
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(throttle.admit("empty", 1.0, suppressed));
    EXPECT_EQ(suppressed, 0u);
  }
}

}  // namespace
