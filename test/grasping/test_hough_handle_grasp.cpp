#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/grasping/hough_handle_grasp.h>
#include <pcl_grasp/synthetic/household_objects.h>

#include <gtest/gtest.h>

#include "grasp_test_helpers.h"
#include "mug_test_helpers.h"

#include <cmath>
#include <cstdio>

using pcl_grasp::Grasp;
using pcl_grasp::GraspRequest;
using pcl_grasp::HoughHandleGrasp;
using pcl_grasp_test::alignedSample;
using pcl_grasp_test::angleDeg;

namespace
{
GraspRequest
request(const pcl_grasp_test::XYZCloud::ConstPtr& cloud)
{
  return {cloud, "mug", {}, std::nullopt};
}
}  // namespace

TEST(HoughHandleGrasp, GraspsTheHandleBarApproachingTheBody)
{
  pcl_grasp::synthetic::MugParameters mug;
  mug.handle_angle_rad = 0.7f;
  const auto object = alignedSample(pcl_grasp::synthetic::makeMug(mug));
  HoughHandleGrasp estimator;
  const Grasp grasp = estimator.estimate(request(object.cloud)).transformed(object.to_input);
  const double distance = pcl_grasp_test::distanceFromHandleCentreLine(mug, grasp.position);
  const Eigen::Vector3f to_axis(-grasp.position.x(), -grasp.position.y(), 0.f);
  const double approach_error = angleDeg(grasp.approach(), to_axis);
  std::printf("hough: %.2f mm from the centre line, approach %.2f deg off the axis, width %.2f "
              "mm\n",
              1e3 * distance, approach_error, 1e3 * grasp.width);
  EXPECT_LT(distance, 0.005);
  EXPECT_LT(approach_error, 10.0);
  EXPECT_TRUE(pcl_grasp_test::isRotation(grasp.frame));
  EXPECT_TRUE(grasp.feasible);
  EXPECT_EQ(grasp.strategy, "hough_handle");
}

TEST(HoughHandleGrasp, AGlassHasNoHandle)
{
  const auto object = alignedSample(pcl_grasp::synthetic::makeGlass());
  try {
    HoughHandleGrasp().estimate(request(object.cloud));
    FAIL() << "no error";
  }
  catch (const pcl_grasp::InputError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("hough_handle: no handle found (", 0), 0u)
        << error.what();
  }
}
