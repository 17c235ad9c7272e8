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

TEST(PlateRimGrasp, WithTheCameraKnownGripsTheRimOnItsSideWiderByTheViewClearance)
{
  // A bowl seen from anywhere around: the rim grasp is on the camera's side, approached from it
  // (the hand moves through the space the camera saw free), and it is the unturned rule's grasp
  // turned about the axis, opened by view_clearance.
  const pcl_grasp::synthetic::BowlParameters bowl;
  const auto object = alignedSample(pcl_grasp::synthetic::makeBowl(bowl), 20000);
  const Grasp unknown = PlateRimGrasp().estimate(request(object.cloud));
  for (const float azimuth_deg : {0.f, 90.f, 180.f, 250.f}) {
    SCOPED_TRACE(azimuth_deg);
    const float a = azimuth_deg * static_cast<float>(M_PI) / 180.f;
    GraspRequest r = request(object.cloud);
    r.sensor_origin = Eigen::Vector3f(0.6f * std::cos(a), 0.6f * std::sin(a), 0.5f);
    const Grasp grasp = PlateRimGrasp().estimate(r);
    const Eigen::Vector3f towards_camera(std::cos(a), std::sin(a), 0.f);
    const float radial = std::hypot(grasp.position.x(), grasp.position.y());
    EXPECT_GT(grasp.position.dot(towards_camera), 0.95f * radial);
    EXPECT_LT(grasp.approach().dot(towards_camera), -0.1f);
    EXPECT_NEAR(radial, std::hypot(unknown.position.x(), unknown.position.y()), 0.003f);
    EXPECT_NEAR(grasp.position.z(), unknown.position.z(), 0.003f);
    EXPECT_NEAR(grasp.width, unknown.width + PlateRimGrasp::Parameters().view_clearance, 0.002f);
    EXPECT_TRUE(pcl_grasp_test::isRotation(grasp.frame));
    EXPECT_TRUE(grasp.feasible);
  }
}

TEST(PlateRimGrasp, AnOvalDishNarrowerThanTheOpeningIsHeldWholeWhereverTheCameraIs)
{
  // 19 cm long, 12 cm across its minor axis (the aligned frame's Y): narrower across than the
  // gripper opens, so infeasible as a rim grasp from any side. Measured in the turned frame, the
  // camera at +Y would see it 19 cm "across".
  pcl_grasp::synthetic::BowlParameters dish;
  dish.top_radius = 0.06f;
  dish.base_radius = 0.03f;
  dish.height = 0.04f;
  pcl_grasp::TriangleMesh mesh = pcl_grasp::synthetic::makeBowl(dish);
  mesh.transform(Eigen::Affine3f(Eigen::Scaling(1.6f, 1.f, 1.f)));
  const auto object = alignedSample(mesh, 20000);
  GraspRequest r = request(object.cloud);
  r.gripper.max_opening = 0.125f;
  for (const float x : {0.6f, 0.f}) {
    r.sensor_origin = Eigen::Vector3f(x, 0.6f - x, 0.4f);
    const Grasp grasp = PlateRimGrasp().estimate(r);
    EXPECT_FALSE(grasp.feasible);
    ASSERT_FALSE(grasp.warnings.empty());
    EXPECT_NE(grasp.warnings.back().find("held across its body"), std::string::npos);
  }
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
  parameters = {};
  parameters.view_clearance = -0.001f;
  EXPECT_THROW(PlateRimGrasp{parameters}, pcl_grasp::ParameterError);
}
