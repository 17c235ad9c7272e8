#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/grasping/bottle_grasp.h>
#include <pcl_grasp/synthetic/household_objects.h>

#include <gtest/gtest.h>

#include "grasp_test_helpers.h"

#include <cmath>
#include <cstdio>

using pcl_grasp::BottleGrasp;
using pcl_grasp::Grasp;
using pcl_grasp::GraspRequest;
using pcl_grasp_test::alignedSample;
using pcl_grasp_test::angleDeg;

namespace
{
GraspRequest
request(const pcl_grasp_test::XYZCloud::ConstPtr& cloud)
{
  return {cloud, "bottle", {}, std::nullopt};
}

double
centroidZ(const pcl_grasp_test::XYZCloud& cloud)
{
  double sum = 0.0;
  for (const auto& p : cloud)
    sum += p.z;
  return sum / static_cast<double>(cloud.size());
}
}  // namespace

TEST(BottleGrasp, PaperPlacementGraspsAtTheCentroidOnTheAxisWithItsDiameter)
{
  const pcl_grasp::synthetic::BottleParameters bottle;
  const auto object = alignedSample(pcl_grasp::synthetic::makeBottle(bottle));
  BottleGrasp estimator(BottleGrasp::paperParameters());
  const Grasp grasp = estimator.estimate(request(object.cloud));
  std::printf("bottle: %.2f mm off the axis, %.3f mm from the centroid height, width error %.2f "
              "mm\n",
              1e3 * std::hypot(grasp.position.x(), grasp.position.y()),
              1e3 * std::abs(grasp.position.z() - centroidZ(*object.cloud)),
              1e3 * (grasp.width - 2.f * bottle.body_radius));
  // On the axis (the aligned frame's Z axis), at the centroid's height, inside the body.
  EXPECT_LT(std::hypot(grasp.position.x(), grasp.position.y()), 0.003);
  EXPECT_NEAR(grasp.position.z(), centroidZ(*object.cloud), 1e-4);
  EXPECT_LT(grasp.position.z(), bottle.body_height);
  EXPECT_NEAR(grasp.width, 2.f * bottle.body_radius, 0.003f);
  EXPECT_NEAR(grasp.approach().z(), 0.f, 1e-6f);
  EXPECT_NEAR(grasp.closing().z(), 0.f, 1e-6f);
  EXPECT_TRUE(pcl_grasp_test::isRotation(grasp.frame));
  EXPECT_TRUE(grasp.feasible);
  EXPECT_EQ(grasp.strategy, "bottle_side");
  EXPECT_EQ(grasp.object_class, "bottle");
  EXPECT_TRUE(grasp.warnings.empty());
}

TEST(BottleGrasp, BodyPlacementOnANarrowBodyGraspsOnTheAxis)
{
  // 44 mm across: its middle, 22 mm behind the near surface, is within the fingers' reach
  // (max_depth_fraction 0.6 x 40 mm = 24 mm).
  pcl_grasp::synthetic::BottleParameters bottle;
  bottle.body_radius = 0.022f;
  bottle.neck_radius = 0.01f;
  const auto object = alignedSample(pcl_grasp::synthetic::makeBottle(bottle));
  const Grasp grasp = BottleGrasp().estimate(request(object.cloud));
  EXPECT_LT(std::hypot(grasp.position.x(), grasp.position.y()), 0.002);
  EXPECT_NEAR(grasp.position.z(), centroidZ(*object.cloud), 1e-4);
  EXPECT_NEAR(grasp.width, 2.f * bottle.body_radius, 0.003f);
  EXPECT_TRUE(grasp.warnings.empty());
}

TEST(BottleGrasp, BodyPlacementKeepsAWideBodyWithinTheFingersReach)
{
  // 80 mm across: the gripping point stays max_depth_fraction * finger_depth = 24 mm behind the
  // near surface (16 mm in front of the axis), so that the palm clears the body.
  pcl_grasp::synthetic::BottleParameters bottle;
  bottle.body_radius = 0.04f;
  const auto object = alignedSample(pcl_grasp::synthetic::makeBottle(bottle));
  pcl_grasp::GripperModel gripper;
  const Grasp grasp = BottleGrasp().estimate({object.cloud, "bottle", gripper, std::nullopt});
  const Eigen::Vector3f axis_point(0.f, 0.f, grasp.position.z());
  const float in_front = (axis_point - grasp.position).dot(grasp.approach());
  EXPECT_NEAR(in_front, bottle.body_radius - 0.6f * gripper.finger_depth, 0.002f);
  EXPECT_NEAR((grasp.position - axis_point).dot(grasp.closing()), 0.f, 0.002f);
  EXPECT_NEAR(grasp.width, 2.f * bottle.body_radius, 0.003f);
  EXPECT_TRUE(grasp.feasible);
}

TEST(BottleGrasp, BodyPlacementClosesAcrossTheNarrowSideOfAFlatBody)
{
  // A 100 x 60 mm carton seen whole: the fingers close across its 60 mm, not its diagonal.
  pcl_grasp::synthetic::BoxParameters box;
  box.size_x = 0.1f;
  box.size_y = 0.06f;
  box.size_z = 0.2f;
  const auto object = alignedSample(pcl_grasp::synthetic::makeBox(box));
  const Grasp grasp = BottleGrasp().estimate(request(object.cloud));
  EXPECT_NEAR(grasp.width, box.size_y, 0.003f);
  EXPECT_TRUE(grasp.feasible);
  const Grasp paper = BottleGrasp(BottleGrasp::paperParameters()).estimate(request(object.cloud));
  EXPECT_GT(paper.width, 0.085f);  // the paper's 45-degree closing spans the diagonal
}

TEST(BottleGrasp, BodyPlacementCentresAOneSidedView)
{
  // Only the half of a 60 mm body facing the sensor at -Y: its centroid lies about 19 mm in front
  // of the axis; the gripping point goes to the axis (the body's width says how deep it is).
  pcl_grasp::synthetic::BottleParameters bottle;
  bottle.body_radius = 0.02f;
  bottle.neck_radius = 0.01f;
  const auto object = alignedSample(pcl_grasp::synthetic::makeBottle(bottle));
  auto front = std::make_shared<pcl_grasp_test::XYZCloud>();
  for (const auto& p : *object.cloud)
    if (p.y < 0.f)
      front->push_back(p);
  GraspRequest r = request(front);
  r.sensor_origin = Eigen::Vector3f(0.f, -1.f, 0.3f);
  const Grasp grasp = BottleGrasp().estimate(r);
  EXPECT_LT(std::hypot(grasp.position.x(), grasp.position.y()), 0.002);
  // The view's width (the diameter across the line of sight) plus view_clearance: the far side
  // is not seen.
  EXPECT_NEAR(grasp.width, 2.f * bottle.body_radius + BottleGrasp::Parameters{}.view_clearance,
              0.003f);
  const Grasp paper = BottleGrasp(BottleGrasp::paperParameters()).estimate(r);
  EXPECT_GT(-paper.position.y(), 0.01f);
  EXPECT_NEAR(paper.width, 2.f * bottle.body_radius, 0.003f);
}

TEST(BottleGrasp, ViewClearanceStopsAtTheMaximumOpeningAndIsValidated)
{
  // A 40 mm body seen from the sensor: width 40 mm + 30 mm clearance would exceed a 60 mm
  // gripper, so it stops at 60 mm; a negative clearance is refused.
  pcl_grasp::synthetic::BottleParameters bottle;
  bottle.body_radius = 0.02f;
  bottle.neck_radius = 0.01f;
  const auto object = alignedSample(pcl_grasp::synthetic::makeBottle(bottle));
  GraspRequest r = request(object.cloud);
  r.sensor_origin = Eigen::Vector3f(0.f, -1.f, 0.3f);
  r.gripper.max_opening = 0.06f;
  BottleGrasp::Parameters p;
  p.view_clearance = 0.03f;
  const Grasp grasp = BottleGrasp(p).estimate(r);
  EXPECT_TRUE(grasp.feasible);
  EXPECT_FLOAT_EQ(grasp.width, 0.06f);
  p.view_clearance = -0.001f;
  EXPECT_THROW(BottleGrasp{p}, pcl_grasp::ParameterError);
}

TEST(BottleGrasp, MidHeightOption)
{
  const pcl_grasp::synthetic::BottleParameters bottle;
  const auto object = alignedSample(pcl_grasp::synthetic::makeBottle(bottle));
  BottleGrasp::Parameters parameters;
  parameters.height = BottleGrasp::Height::mid_height;
  BottleGrasp estimator(parameters);
  const Grasp grasp = estimator.estimate(request(object.cloud));
  const float total = bottle.body_height + bottle.shoulder_height + bottle.neck_height;
  EXPECT_NEAR(grasp.position.z(), 0.5f * total, 0.001f);
  // Mid-height (0.12 m) is still on the 0.15 m body.
  EXPECT_NEAR(grasp.width, 2.f * bottle.body_radius, 0.003f);
}

TEST(BottleGrasp, ApproachesFromTheSensorSide)
{
  const auto object = alignedSample(pcl_grasp::synthetic::makeBottle());
  BottleGrasp estimator;
  GraspRequest r = request(object.cloud);
  r.sensor_origin = Eigen::Vector3f(0.f, -1.f, 0.5f);
  const Grasp grasp = estimator.estimate(r);
  // Horizontal, from the sensor (at -Y) towards the axis: +Y.
  EXPECT_LT(angleDeg(grasp.approach(), Eigen::Vector3f::UnitY()), 0.5);
}

TEST(BottleGrasp, PaperPlacementWithoutSensorApproachesFromTheReferencePoint)
{
  const auto object = alignedSample(pcl_grasp::synthetic::makeBottle());
  BottleGrasp estimator(BottleGrasp::paperParameters());
  const Grasp grasp = estimator.estimate(request(object.cloud));
  EXPECT_LT(angleDeg(grasp.approach(), Eigen::Vector3f(-1.f, -1.f, 0.f)), 0.01);

  BottleGrasp::Parameters absolute = BottleGrasp::paperParameters();
  absolute.reference_relative_to_centroid = false;
  absolute.reference_point = Eigen::Vector2f(grasp.position.x() + 0.1f, grasp.position.y());
  const Grasp from_point = BottleGrasp(absolute).estimate(request(object.cloud));
  EXPECT_LT(angleDeg(from_point.approach(), -Eigen::Vector3f::UnitX()), 0.01);
}

TEST(BottleGrasp, WiderThanTheGripperIsInfeasibleWithAWarning)
{
  pcl_grasp::synthetic::BottleParameters bottle;
  bottle.body_radius = 0.05f;  // 100 mm across, the gripper opens 85 mm
  const auto object = alignedSample(pcl_grasp::synthetic::makeBottle(bottle));
  const Grasp grasp = BottleGrasp().estimate(request(object.cloud));
  EXPECT_NEAR(grasp.width, 0.1f, 0.003f);
  EXPECT_FALSE(grasp.feasible);
  EXPECT_EQ(grasp.score, 0.f);
  ASSERT_EQ(grasp.warnings.size(), 1u);
  EXPECT_NE(grasp.warnings[0].find("max_opening"), std::string::npos);
}

TEST(BottleGrasp, RejectsTooFewPointsAndBadParameters)
{
  auto cloud = std::make_shared<pcl_grasp_test::XYZCloud>();
  cloud->push_back({0.f, 0.f, 0.f});
  EXPECT_THROW(BottleGrasp().estimate(request(cloud)), pcl_grasp::InputError);
  EXPECT_THROW(BottleGrasp().estimate(request(nullptr)), pcl_grasp::InputError);
  BottleGrasp::Parameters parameters;
  parameters.slab_half_height_fraction = 0.f;
  EXPECT_THROW(BottleGrasp{parameters}, pcl_grasp::ParameterError);
  parameters = BottleGrasp::Parameters();
  parameters.max_depth_fraction = 0.f;
  EXPECT_THROW(BottleGrasp{parameters}, pcl_grasp::ParameterError);
}
