#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/grasping/mug_handle_grasp.h>
#include <pcl_grasp/synthetic/household_objects.h>

#include <gtest/gtest.h>

#include "grasp_test_helpers.h"
#include "mug_test_helpers.h"

#include <cmath>
#include <cstdio>

using pcl_grasp::Grasp;
using pcl_grasp::GraspRequest;
using pcl_grasp::MugHandleGrasp;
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

TEST(MugHandleGrasp, GraspsTheHandleBarApproachingTheAxis)
{
  for (const float angle : {0.f, 0.7f, 2.5f, -2.f}) {
    pcl_grasp::synthetic::MugParameters mug;
    mug.handle_angle_rad = angle;
    const auto object = alignedSample(pcl_grasp::synthetic::makeMug(mug));
    MugHandleGrasp estimator;
    // Back in the generator's frame, where the handle's geometry is known.
    const Grasp grasp = estimator.estimate(request(object.cloud)).transformed(object.to_input);
    const double distance = pcl_grasp_test::distanceFromHandleCentreLine(mug, grasp.position);
    const Eigen::Vector3f to_axis(-grasp.position.x(), -grasp.position.y(), 0.f);
    const double approach_error = angleDeg(grasp.approach(), to_axis);
    std::printf("handle at %.2f rad: %.2f mm from the centre line, approach %.2f deg off the "
                "axis, width %.2f mm\n",
                angle, 1e3 * distance, approach_error, 1e3 * grasp.width);
    EXPECT_LT(distance, 0.005) << "handle angle " << angle;
    EXPECT_LT(approach_error, 10.0) << "handle angle " << angle;
    // Closing horizontal, across the bar: the tube's diameter, opened by the bar clearance.
    EXPECT_NEAR(grasp.closing().z(), 0.f, 1e-5f);
    EXPECT_NEAR(grasp.width,
                2.f * mug.handle_minor_radius + MugHandleGrasp::Parameters().bar_clearance,
                0.002f);
    EXPECT_TRUE(pcl_grasp_test::isRotation(grasp.frame));
    EXPECT_TRUE(grasp.feasible);
    EXPECT_GT(grasp.score, 0.5f);
    EXPECT_EQ(grasp.strategy, "mug_handle");
  }
}

// Why the bar: the paper's plain mean of the handle points lies inside the loop, off the handle.
TEST(MugHandleGrasp, ThePlainHandleMeanLiesOffTheHandle)
{
  const pcl_grasp::synthetic::MugParameters mug;
  const auto object = alignedSample(pcl_grasp::synthetic::makeMug(mug));
  MugHandleGrasp::Parameters parameters;
  parameters.bar_half_height_fraction = 10.f;  // the slab takes every handle point
  parameters.max_bar_fraction = 1.f;           // and the whole loop then counts as the bar
  const Grasp grasp =
      MugHandleGrasp(parameters).estimate(request(object.cloud)).transformed(object.to_input);
  const double distance = pcl_grasp_test::distanceFromHandleCentreLine(mug, grasp.position);
  std::printf("plain handle mean: %.2f mm from the centre line\n", 1e3 * distance);
  EXPECT_GT(distance, 0.005);
}

TEST(MugHandleGrasp, AGlassHasNoHandle)
{
  const auto object = alignedSample(pcl_grasp::synthetic::makeGlass());
  try {
    MugHandleGrasp().estimate(request(object.cloud));
    FAIL() << "no error";
  }
  catch (const pcl_grasp::InputError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("mug_handle: no handle found (", 0), 0u)
        << error.what();
  }
}

TEST(MugHandleGrasp, RejectsBadParameters)
{
  MugHandleGrasp::Parameters parameters;
  parameters.min_handle_points = 0;
  EXPECT_THROW(MugHandleGrasp{parameters}, pcl_grasp::ParameterError);
  parameters = {};
  parameters.cylinder.rotation_steps = 1;
  EXPECT_THROW(MugHandleGrasp{parameters}, pcl_grasp::ParameterError);
}
