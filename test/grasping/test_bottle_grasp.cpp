#include <pcl_grasp/errors.h>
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

TEST(BottleGrasp, GraspsAtTheCentroidOnTheAxisWithItsDiameter)
{
  const pcl_grasp::synthetic::BottleParameters bottle;
  const auto object = alignedSample(pcl_grasp::synthetic::makeBottle(bottle));
  BottleGrasp estimator;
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

TEST(BottleGrasp, WithoutSensorApproachesFromThePapersReferencePoint)
{
  const auto object = alignedSample(pcl_grasp::synthetic::makeBottle());
  BottleGrasp estimator;
  const Grasp grasp = estimator.estimate(request(object.cloud));
  EXPECT_LT(angleDeg(grasp.approach(), Eigen::Vector3f(-1.f, -1.f, 0.f)), 0.01);

  BottleGrasp::Parameters absolute;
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
}
