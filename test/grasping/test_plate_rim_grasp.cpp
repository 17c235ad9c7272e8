#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/grasping/plate_rim_grasp.h>
#include <pcl_grasp/synthetic/household_objects.h>

#include <gtest/gtest.h>

#include "grasp_test_helpers.h"

#include <cmath>
#include <cstdio>

using pcl_grasp::Grasp;
using pcl_grasp::GraspRequest;
using pcl_grasp::PlateRimGrasp;
using pcl_grasp_test::alignedSample;

namespace
{
GraspRequest
request(const pcl_grasp_test::XYZCloud::ConstPtr& cloud)
{
  return {cloud, "plate", {}, std::nullopt};
}
}  // namespace

TEST(PlateRimGrasp, GraspsThePlateOnItsRimClosingAcrossIt)
{
  const pcl_grasp::synthetic::PlateParameters plate;
  const auto object = alignedSample(pcl_grasp::synthetic::makePlate(plate), 20000);
  const Grasp grasp = PlateRimGrasp().estimate(request(object.cloud));
  // On the rim: at the outer radius, between the rim's lower (height - thickness) and upper face.
  const float radial = std::hypot(grasp.position.x(), grasp.position.y());
  std::printf("plate: radial error %.2f mm, height error %.2f mm, closing %.1f deg from vertical, "
              "width %.2f mm (rim %.1f mm)\n",
              1e3 * (radial - plate.radius),
              1e3 * (grasp.position.z() - (plate.height - 0.5f * plate.thickness)),
              pcl_grasp_test::angleDeg(grasp.closing().cwiseAbs(), Eigen::Vector3f::UnitZ()),
              1e3 * grasp.width, 1e3 * plate.thickness);
  EXPECT_NEAR(radial, plate.radius, 0.003f);
  EXPECT_NEAR(grasp.position.z(), plate.height - 0.5f * plate.thickness, 0.001f);
  // The rule: from the widest slab (the rim) down and in towards the narrowest (the well's edge),
  // in the vertical plane through the grasp point.
  const Eigen::Vector3f outward(grasp.position.x() / radial, grasp.position.y() / radial, 0.f);
  EXPECT_LT(grasp.approach().dot(outward), -0.5f);
  EXPECT_LT(grasp.approach().z(), 0.f);
  // Closing across the rim's thickness (vertical), as far as orthogonality to the approach allows.
  EXPECT_NEAR(std::abs(grasp.closing().z()), std::hypot(grasp.approach().x(), grasp.approach().y()),
              0.01f);
  EXPECT_GT(std::abs(grasp.closing().z()), std::cos(35.f * float(M_PI) / 180.f));
  EXPECT_GE(grasp.width, plate.thickness - 0.0005f);
  // The rim's span along the tilted closing: thickness / cos(tilt), plus up to 1 mm for the
  // neighbourhood's curvature along the round rim.
  EXPECT_LE(grasp.width, (plate.thickness + 0.001f) / std::abs(grasp.closing().z()));
  EXPECT_TRUE(pcl_grasp_test::isRotation(grasp.frame));
  EXPECT_TRUE(grasp.feasible);
  EXPECT_EQ(grasp.strategy, "plate_rim");
}

TEST(PlateRimGrasp, GraspsABowlOnItsRim)
{
  const pcl_grasp::synthetic::BowlParameters bowl;
  const auto object = alignedSample(pcl_grasp::synthetic::makeBowl(bowl), 20000);
  const Grasp grasp = PlateRimGrasp().estimate(request(object.cloud));
  const float radial = std::hypot(grasp.position.x(), grasp.position.y());
  // Between the outer and the inner edge of the rim, at its height.
  EXPECT_LT(radial, bowl.top_radius + 0.001f);
  EXPECT_GT(radial, bowl.top_radius - 0.006f);
  EXPECT_GT(grasp.position.z(), bowl.height - 0.008f);
  EXPECT_LT(grasp.approach().z(), 0.f);
  EXPECT_TRUE(grasp.feasible);
  EXPECT_LT(grasp.width, 0.02f);
}

TEST(PlateRimGrasp, TooThickARimIsInfeasible)
{
  const auto object = alignedSample(pcl_grasp::synthetic::makePlate(), 20000);
  GraspRequest r = request(object.cloud);
  r.gripper.max_opening = 0.002f;  // thinner than the 4 mm rim
  const Grasp grasp = PlateRimGrasp().estimate(r);
  EXPECT_FALSE(grasp.feasible);
  ASSERT_FALSE(grasp.warnings.empty());
  EXPECT_NE(grasp.warnings.back().find("rim"), std::string::npos);
}

TEST(PlateRimGrasp, RejectsBadParameters)
{
  PlateRimGrasp::Parameters parameters;
  parameters.buckets = 1;
  EXPECT_THROW(PlateRimGrasp{parameters}, pcl_grasp::ParameterError);
  parameters = {};
  parameters.neighbourhood_radius = -1.f;
  EXPECT_THROW(PlateRimGrasp{parameters}, pcl_grasp::ParameterError);
}
