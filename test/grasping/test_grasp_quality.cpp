#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/grasping/grasp.h>
#include <pcl_grasp/grasping/grasp_quality.h>
#include <pcl_grasp/grasping/gripper_model.h>
#include <pcl_grasp/synthetic/household_objects.h>
#include <pcl_grasp/synthetic/lathe.h>
#include <pcl_grasp/synthetic/primitives.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

// White-box: the exact triangle tests and the tree that culls for them (private to the module).
#include "../../grasping/src/grasp_quality_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

using pcl_grasp::Grasp;
using pcl_grasp::GraspQuality;
using pcl_grasp::GraspVerdict;
using pcl_grasp::GripperModel;
using pcl_grasp::TriangleMesh;

namespace
{
constexpr float kCanRadius = 0.033f;
constexpr float kCanHeight = 0.12f;

/** The default gripper's palm stands finger_depth - fingertip_reach = 0.03 m behind the gripping
 * point, inside a 0.033 m can grasped on its axis; most tests use fingers 0.06 m long so that
 * they test one thing at a time (PalmOfTheDefaultGripper... shows the default). */
GripperModel
longFingers()
{
  GripperModel gripper;
  gripper.finger_depth = 0.06f;
  return gripper;
}

GraspQuality
quality(const TriangleMesh& mesh, const GripperModel& gripper = longFingers())
{
  GraspQuality q;
  q.setGripper(gripper);
  q.setMesh(mesh);
  return q;
}

Grasp
makeGrasp(const Eigen::Vector3f& position, const Eigen::Vector3f& approach,
          const Eigen::Vector3f& closing, float width)
{
  Grasp grasp;
  grasp.position = position;
  grasp.frame = Grasp::makeFrame(approach, closing);
  grasp.width = width;
  return grasp;
}

TriangleMesh
can()
{
  pcl_grasp::synthetic::CanParameters parameters;
  parameters.radius = kCanRadius;
  parameters.height = kCanHeight;
  return pcl_grasp::synthetic::makeCan(parameters);  // 96 segments: vertices on +-X and +-Y
}

/** Side grasp across the can at mid height: approach +X, closing +Y, as wide as the can. */
Grasp
canSideGrasp(float height = 0.5f * kCanHeight)
{
  return makeGrasp({0.f, 0.f, height}, Eigen::Vector3f::UnitX(), Eigen::Vector3f::UnitY(),
                   2.f * kCanRadius);
}

/** A frustum about Z, base on z = 0, height h, radius r_mid at mid height, its side tilted by
 * slope_deg from the vertical (so its outward normal is slope_deg from the horizontal). */
TriangleMesh
frustum(float r_mid, float h, float slope_deg)
{
  const float spread = 0.5f * h * std::tan(slope_deg * float(M_PI) / 180.f);
  return pcl_grasp::synthetic::makeLathe(
      {{0.f, 0.f}, {r_mid + spread, 0.f}, {r_mid - spread, h}, {0.f, h}}, 96);
}

void
flipWinding(TriangleMesh& mesh)
{
  for (auto& t : mesh.triangles)
    std::swap(t[1], t[2]);
}

/** The error message of the ParameterError or InputError statement throws ("" if none). */
template <typename Error, typename Statement>
std::string
errorMessage(Statement statement)
{
  try {
    statement();
  }
  catch (const Error& error) {
    return error.what();
  }
  return "";
}

void
expectNear(const Eigen::Vector3f& actual, const Eigen::Vector3f& expected, float tolerance)
{
  EXPECT_LT((actual - expected).norm(), tolerance)
      << "actual (" << actual.transpose() << "), expected (" << expected.transpose() << ")";
}
}  // namespace

TEST(GraspQuality, GoodSideGraspOnACanPassesEveryCheck)
{
  const GraspVerdict verdict = quality(can()).evaluate(canSideGrasp());
  EXPECT_TRUE(verdict.success) << verdict.failedChecks().front();
  ASSERT_EQ(verdict.checks.size(), 5u);
  EXPECT_EQ(verdict.check("collision").value, 0.0);
  ASSERT_TRUE(verdict.has_contact[0] && verdict.has_contact[1]);
  // Finger 0 stands on the -closing (-Y) side and meets the can's vertical edge at -Y.
  expectNear(verdict.contacts[0], {0.f, -kCanRadius, 0.06f}, 1e-6f);
  expectNear(verdict.contacts[1], {0.f, kCanRadius, 0.06f}, 1e-6f);
  expectNear(verdict.normals[0], -Eigen::Vector3f::UnitY(), 1e-5f);
  expectNear(verdict.normals[1], Eigen::Vector3f::UnitY(), 1e-5f);
  EXPECT_NEAR(verdict.check("contact").value, 0.0, 1e-6);
  EXPECT_NEAR(verdict.check("width").value, 2.0 * kCanRadius, 1e-6);
  EXPECT_NEAR(verdict.check("antipodal").value, 0.0, 0.01);
  EXPECT_NEAR(verdict.check("stability").value, 0.0, 1e-5);
  EXPECT_EQ(verdict.check("antipodal").unit, "deg");
  EXPECT_EQ(verdict.check("width").unit, "m");
}

TEST(GraspQuality, ChecksComeInTheDocumentedOrder)
{
  const GraspVerdict verdict = quality(can()).evaluate(canSideGrasp());
  const std::vector<std::string> names = {"collision", "contact", "width", "antipodal",
                                          "stability"};
  ASSERT_EQ(verdict.checks.size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i)
    EXPECT_EQ(verdict.checks[i].name, names[i]);
  EXPECT_TRUE(verdict.failedChecks().empty());
  EXPECT_THROW(verdict.check("grip"), pcl_grasp::ParameterError);
}

TEST(GraspQuality, PalmOfTheDefaultGripperHitsACanGraspedOnItsAxis)
{
  // The palm's front is 0.04 - 0.01 = 0.03 m behind the axis; the can's side is 0.033 m behind.
  const GraspVerdict verdict = quality(can(), GripperModel{}).evaluate(canSideGrasp());
  EXPECT_FALSE(verdict.check("collision").passed);
  EXPECT_NEAR(verdict.check("collision").value, 0.003, 1e-6);
  EXPECT_NE(verdict.check("collision").detail.find("palm"), std::string::npos);
  EXPECT_EQ(verdict.failedChecks(), std::vector<std::string>{"collision"});
}

TEST(GraspQuality, TopDownGraspWithThePalmBelowTheTopCollides)
{
  // Approach straight down onto the can's centre: the palm's front stands 0.06 - 0.01 = 0.05 m
  // above the gripping point (z = 0.11), 0.01 m below the lid.
  const Grasp grasp = makeGrasp({0.f, 0.f, 0.06f}, -Eigen::Vector3f::UnitZ(),
                                Eigen::Vector3f::UnitY(), 2.f * kCanRadius);
  const GraspVerdict verdict = quality(can()).evaluate(grasp);
  EXPECT_FALSE(verdict.success);
  EXPECT_FALSE(verdict.check("collision").passed);
  EXPECT_NEAR(verdict.check("collision").value, 0.01, 1e-6);
  EXPECT_NE(verdict.check("collision").detail.find("palm"), std::string::npos);
  EXPECT_TRUE(verdict.check("contact").passed);
}

TEST(GraspQuality, FingersOpenedTooNarrowStartInsideTheCan)
{
  Grasp grasp = canSideGrasp();
  grasp.width = 0.02f;  // fingers open to 0.03 m, inside the 0.066 m can
  const GraspVerdict verdict = quality(can()).evaluate(grasp);
  EXPECT_FALSE(verdict.check("collision").passed);
  // The finger sweeps in from x = -0.13 to its tip at 0.01 and meets the can's back near
  // x = -sqrt(0.033^2 - 0.016^2) = -0.0289.
  EXPECT_GT(verdict.check("collision").value, 0.035);
  EXPECT_NE(verdict.check("collision").detail.find("finger"), std::string::npos);
  EXPECT_FALSE(verdict.success);
}

TEST(GraspQuality, PadsTouchingTheFacesWithinTheToleranceDoNotCollide)
{
  // A box 0.06 m across the closing direction; the pads open at width + 0.01.
  const GraspQuality q = quality(pcl_grasp::synthetic::makeBox(0.04f, 0.06f, 0.1f));
  const Eigen::Vector3f position(0.f, 0.f, 0.05f);
  const Eigen::Vector3f x = Eigen::Vector3f::UnitX(), y = Eigen::Vector3f::UnitY();

  const GraspVerdict touching = q.evaluate(makeGrasp(position, x, y, 0.05f));
  EXPECT_TRUE(touching.success);
  EXPECT_EQ(touching.check("collision").value, 0.0);
  EXPECT_NEAR(touching.check("width").value, 0.06, 1e-6);

  // 0.5 mm into each face: within collision_tolerance (1 mm).
  EXPECT_TRUE(q.evaluate(makeGrasp(position, x, y, 0.049f)).check("collision").passed);

  // 2 mm into each face: the face reaches through the whole swept finger, back to the box's rear
  // at x = -0.02, 0.03 m behind the fingertips.
  const GraspVerdict deep = q.evaluate(makeGrasp(position, x, y, 0.046f));
  EXPECT_FALSE(deep.check("collision").passed);
  EXPECT_NEAR(deep.check("collision").value, 0.03, 1e-6);
}

TEST(GraspQuality, BoxWiderThanTheOpeningFailsWidth)
{
  // 0.12 m across the closing direction (X), 0.06 m along the approach (Y).
  const GraspQuality q = quality(pcl_grasp::synthetic::makeBox(0.12f, 0.06f, 0.16f));
  const Grasp grasp = makeGrasp({0.f, 0.f, 0.08f}, Eigen::Vector3f::UnitY(),
                                Eigen::Vector3f::UnitX(), 0.12f);
  const GraspVerdict verdict = q.evaluate(grasp);
  EXPECT_FALSE(verdict.check("width").passed);
  EXPECT_NEAR(verdict.check("width").value, 0.12, 1e-6);
  expectNear(verdict.contacts[0], {-0.06f, 0.f, 0.08f}, 1e-6f);
  expectNear(verdict.contacts[1], {0.06f, 0.f, 0.08f}, 1e-6f);
  // The fingers open only to max_opening = 0.085 m: inside the box.
  EXPECT_FALSE(verdict.check("collision").passed);
  EXPECT_TRUE(verdict.check("antipodal").passed);
}

TEST(GraspQuality, SlopeBeyondTheFrictionConeFailsAntipodal)
{
  // The pads first meet the frustum at their lower edge, 0.01 m below the gripping point, where
  // it is 2 (0.025 + 0.01 tan 40) wide; the normal there is 40 deg from the closing direction,
  // beyond atan(0.5) = 26.6 deg.
  const float r_contact = 0.025f + 0.01f * std::tan(40.f * float(M_PI) / 180.f);
  const Grasp grasp = makeGrasp({0.f, 0.f, 0.025f}, Eigen::Vector3f::UnitX(),
                                Eigen::Vector3f::UnitY(), 2.f * r_contact);
  const GraspVerdict verdict = quality(frustum(0.025f, 0.05f, 40.f)).evaluate(grasp);
  EXPECT_EQ(verdict.failedChecks(), std::vector<std::string>{"antipodal"});
  EXPECT_NEAR(verdict.check("antipodal").value, 40.0, 0.01);
  expectNear(verdict.contacts[0], {0.f, -r_contact, 0.015f}, 1e-6f);
  expectNear(verdict.contacts[1], {0.f, r_contact, 0.015f}, 1e-6f);
  EXPECT_NEAR(verdict.check("contact").value, 0.01, 1e-6);
  EXPECT_NEAR(verdict.check("width").value, 2.0 * r_contact, 1e-6);
  // Outward (facing its finger, on -Y) and, on a frustum narrowing upwards, tilted up.
  EXPECT_GT(verdict.normals[0].z(), 0.f);
  EXPECT_LT(verdict.normals[0].y(), 0.f);
}

TEST(GraspQuality, SlopeWithinTheFrictionConePassesAntipodal)
{
  const float r_contact = 0.025f + 0.01f * std::tan(15.f * float(M_PI) / 180.f);
  const Grasp grasp = makeGrasp({0.f, 0.f, 0.025f}, Eigen::Vector3f::UnitX(),
                                Eigen::Vector3f::UnitY(), 2.f * r_contact);
  const GraspVerdict verdict = quality(frustum(0.025f, 0.05f, 15.f)).evaluate(grasp);
  EXPECT_TRUE(verdict.success);
  EXPECT_NEAR(verdict.check("antipodal").value, 15.0, 0.01);
}

TEST(GraspQuality, FrictionCoefficientSetsTheCone)
{
  // tan 40 deg = 0.84: a friction coefficient of 0.9 holds the 40 deg slope.
  const float r_contact = 0.025f + 0.01f * std::tan(40.f * float(M_PI) / 180.f);
  const Grasp grasp = makeGrasp({0.f, 0.f, 0.025f}, Eigen::Vector3f::UnitX(),
                                Eigen::Vector3f::UnitY(), 2.f * r_contact);
  GraspQuality::Parameters parameters;
  parameters.friction_coefficient = 0.9f;
  GraspQuality q(parameters);
  q.setGripper(longFingers());
  q.setMesh(frustum(0.025f, 0.05f, 40.f));
  EXPECT_TRUE(q.evaluate(grasp).check("antipodal").passed);
}

TEST(GraspQuality, FingerBesideTheObjectFailsContact)
{
  // A 0.02 m square post; the gripping point 0.015 m to its +Y side, so that the post lies wholly
  // between the -Y pad (open at y = -0.02) and the centre plane: the +Y finger closes on air.
  const GraspQuality q = quality(pcl_grasp::synthetic::makeBox(0.02f, 0.02f, 0.1f));
  const Grasp grasp = makeGrasp({0.f, 0.015f, 0.05f}, Eigen::Vector3f::UnitX(),
                                Eigen::Vector3f::UnitY(), 0.06f);
  const GraspVerdict verdict = q.evaluate(grasp);
  EXPECT_TRUE(verdict.check("collision").passed);
  EXPECT_FALSE(verdict.check("contact").passed);
  EXPECT_TRUE(verdict.has_contact[0]);
  EXPECT_FALSE(verdict.has_contact[1]);
  expectNear(verdict.contacts[0], {0.f, -0.01f, 0.05f}, 1e-6f);
  EXPECT_NE(verdict.check("contact").detail.find("+closing"), std::string::npos);
  // Width and friction cannot be judged with one contact.
  EXPECT_EQ(verdict.failedChecks(), (std::vector<std::string>{"contact", "width", "antipodal"}));
  EXPECT_TRUE(verdict.check("stability").passed);
}

TEST(GraspQuality, GripperInsideALargeSolidCollides)
{
  // No triangle comes near the gripper; the closed mesh's inside test finds it buried. Each part
  // is then as deep as its swept length: 0.06 + 0.06 + approach_margin 0.02 for the fingers
  // (finger_depth twice) and the palm (palm_depth + finger_depth).
  const GraspQuality q = quality(pcl_grasp::synthetic::makeBox(0.4f, 0.4f, 0.4f));
  const Grasp grasp = makeGrasp({0.f, 0.f, 0.2f}, Eigen::Vector3f::UnitX(),
                                Eigen::Vector3f::UnitY(), 0.03f);
  const GraspVerdict verdict = q.evaluate(grasp);
  EXPECT_FALSE(verdict.check("collision").passed);
  EXPECT_NEAR(verdict.check("collision").value, 0.14, 1e-6);
  EXPECT_NE(verdict.check("collision").detail.find("inside"), std::string::npos);
  EXPECT_FALSE(verdict.check("contact").passed);
}

TEST(GraspQuality, MugHandleGraspedFromOutsidePasses)
{
  // The default mug's handle bulges out along +X: its tube (radius 0.006) is vertical at
  // x = 0.04 + 0.028, z = 0.05. Approached from outside (-X), closing across the tube (Y).
  const GraspQuality q = quality(pcl_grasp::synthetic::makeMug(), GripperModel{});
  const Grasp grasp = makeGrasp({0.068f, 0.f, 0.05f}, -Eigen::Vector3f::UnitX(),
                                Eigen::Vector3f::UnitY(), 0.012f);
  const GraspVerdict verdict = q.evaluate(grasp);
  EXPECT_TRUE(verdict.success) << verdict.failedChecks().front();
  // The tube is a 16-gon: its width across lies between twice the apothem and the diameter.
  EXPECT_GE(verdict.check("width").value, 2 * 0.006 * std::cos(M_PI / 16) - 1e-6);
  EXPECT_LE(verdict.check("width").value, 0.012 + 1e-6);
  EXPECT_LT(verdict.check("antipodal").value, 12.0);
  EXPECT_LT(std::abs(verdict.contacts[0].y() + 0.006f), 0.0005f);
  EXPECT_LT(std::abs(verdict.contacts[1].y() - 0.006f), 0.0005f);
}

TEST(GraspQuality, MugHandleApproachedThroughTheBodyCollides)
{
  // The same bar approached from the mug's side (+X): the palm stands inside the body.
  const GraspQuality q = quality(pcl_grasp::synthetic::makeMug(), GripperModel{});
  const Grasp grasp = makeGrasp({0.068f, 0.f, 0.05f}, Eigen::Vector3f::UnitX(),
                                Eigen::Vector3f::UnitY(), 0.012f);
  const GraspVerdict verdict = q.evaluate(grasp);
  EXPECT_FALSE(verdict.check("collision").passed);
  EXPECT_NE(verdict.check("collision").detail.find("palm"), std::string::npos);
  EXPECT_TRUE(verdict.check("contact").passed);
}

TEST(GraspQuality, NormalsFaceTheFingersWhateverTheWinding)
{
  TriangleMesh inside_out = can();
  flipWinding(inside_out);
  const GraspVerdict verdict = quality(inside_out).evaluate(canSideGrasp());
  EXPECT_TRUE(verdict.success);
  expectNear(verdict.normals[0], -Eigen::Vector3f::UnitY(), 1e-5f);
  expectNear(verdict.normals[1], Eigen::Vector3f::UnitY(), 1e-5f);
}

TEST(GraspQuality, VerdictMovesWithTheObjectAndTheGrasp)
{
  const Eigen::Affine3f pose = Eigen::Translation3f(0.3f, -0.2f, 0.7f) *
                               Eigen::AngleAxisf(0.7f, Eigen::Vector3f(1.f, 2.f, 3.f).normalized());
  TriangleMesh moved_can = can();
  moved_can.transform(pose);
  // Off the axis and turned by 15.9 deg, so that the contacts are not on symmetric features: the
  // pads meet the vertical edges at 105 and 285 deg (the can has one every 3.75 deg), whose
  // facets are 1 and 2.8 deg from parallel to the pads (a facet within a fraction of a degree
  // would leave the contact anywhere on it).
  const float turn = 15.9f * float(M_PI) / 180.f;
  const Grasp grasp = makeGrasp({0.f, 0.004f, 0.05f},
                                Eigen::Vector3f(std::cos(turn), std::sin(turn), 0.f),
                                Eigen::Vector3f::UnitY(), 2.f * kCanRadius);
  const GraspVerdict reference = quality(can()).evaluate(grasp);
  const GraspVerdict moved = quality(moved_can).evaluate(grasp.transformed(pose));
  ASSERT_EQ(reference.failedChecks(), moved.failedChecks());
  for (std::size_t i = 0; i < reference.checks.size(); ++i)
    EXPECT_NEAR(reference.checks[i].value, moved.checks[i].value, 1e-4) << reference.checks[i].name;
  for (int k = 0; k < 2; ++k) {
    ASSERT_TRUE(moved.has_contact[k]);
    expectNear(moved.contacts[k], pose * reference.contacts[k], 1e-5f);
    expectNear(moved.normals[k], pose.linear() * reference.normals[k], 1e-4f);
  }
}

TEST(GraspQuality, StabilityIsTheClosingLinesDistanceFromTheCentreOfMass)
{
  const GraspVerdict verdict = quality(can()).evaluate(canSideGrasp(0.09f));
  EXPECT_TRUE(verdict.success);
  EXPECT_NEAR(verdict.check("stability").value, 0.09 - 0.06, 1e-6);
  EXPECT_TRUE(verdict.check("stability").passed);
}

TEST(GraspQuality, CentreOfMassOfAClosedBoxIsItsCentre)
{
  const GraspQuality q = quality(pcl_grasp::synthetic::makeBox(0.1f, 0.2f, 0.3f));
  expectNear(q.getCentreOfMass(), {0.f, 0.f, 0.15f}, 1e-7f);
}

TEST(GraspQuality, CentreOfMassOfAnOpenBoxIsItsAreaCentroid)
{
  // Without its lid: the base (area 0.02) at z = 0 and the sides (area 0.18) centred at 0.15.
  TriangleMesh box = pcl_grasp::synthetic::makeBox(0.1f, 0.2f, 0.3f);
  TriangleMesh open = box;
  open.triangles.clear();
  for (std::size_t i = 0; i < box.triangles.size(); ++i)
    if (box.triangleNormal(i).z() < 0.5f)
      open.triangles.push_back(box.triangles[i]);
  ASSERT_EQ(open.triangles.size(), 10u);
  expectNear(quality(open).getCentreOfMass(), {0.f, 0.f, 0.18f * 0.15f / 0.2f}, 1e-6f);
}

TEST(GraspQuality, CentreOfMassOfAFrustumIsItsVolumeCentroidUnlessMiswound)
{
  // A pyramid frustum's centroid height depends only on the ratio of its end areas (~ r^2):
  // h (r0^2 + 2 r0 r1 + 3 r1^2) / (4 (r0^2 + r0 r1 + r1^2)).
  const float r0 = 0.04f, r1 = 0.01f, h = 0.06f;
  const TriangleMesh mesh = pcl_grasp::synthetic::makeLathe(
      {{0.f, 0.f}, {r0, 0.f}, {r1, h}, {0.f, h}}, 32);
  const double z = h * (r0 * r0 + 2 * r0 * r1 + 3 * r1 * r1) / (4 * (r0 * r0 + r0 * r1 + r1 * r1));
  expectNear(quality(mesh).getCentreOfMass(), {0.f, 0.f, float(z)}, 1e-6f);

  // One triangle wound the other way: the volume is no longer trusted; the area centroid is used.
  TriangleMesh miswound = mesh;
  std::swap(miswound.triangles[5][1], miswound.triangles[5][2]);
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  double area = 0.0;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    const double a = mesh.triangleArea(i);
    moment += a * (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]).cast<double>() /
              3.0;
    area += a;
  }
  const Eigen::Vector3f area_centroid = (moment / area).cast<float>();
  ASSERT_GT(std::abs(area_centroid.z() - z), 1e-3);
  expectNear(quality(miswound).getCentreOfMass(), area_centroid, 1e-6f);
}

TEST(GraspQuality, RejectsMissingAndBadMeshes)
{
  GraspQuality q;
  EXPECT_NE(errorMessage<pcl_grasp::InputError>([&] { q.evaluate(canSideGrasp()); })
                .find("GraspQuality: no mesh"),
            std::string::npos);
  EXPECT_THROW(q.getCentreOfMass(), pcl_grasp::InputError);
  EXPECT_NE(errorMessage<pcl_grasp::InputError>([&] { q.setMesh(TriangleMesh{}); })
                .find("GraspQuality: the mesh has no triangles"),
            std::string::npos);

  TriangleMesh non_finite = pcl_grasp::synthetic::makeBox(0.1f, 0.1f, 0.1f);
  non_finite.vertices[3].y() = std::numeric_limits<float>::quiet_NaN();
  EXPECT_NE(errorMessage<pcl_grasp::InputError>([&] { q.setMesh(non_finite); })
                .find("vertex 3 is not finite"),
            std::string::npos);

  TriangleMesh bad_index = pcl_grasp::synthetic::makeBox(0.1f, 0.1f, 0.1f);
  bad_index.triangles[2][1] = 8;
  EXPECT_NE(errorMessage<pcl_grasp::InputError>([&] { q.setMesh(bad_index); })
                .find("triangle 2 indexes vertex 8"),
            std::string::npos);
  bad_index.triangles[2][1] = -1;
  EXPECT_THROW(q.setMesh(bad_index), pcl_grasp::InputError);

  // A failed setMesh keeps the mesh set before.
  q.setMesh(can());
  EXPECT_THROW(q.setMesh(bad_index), pcl_grasp::InputError);
  EXPECT_TRUE(q.evaluate(canSideGrasp()).has_contact[0]);
}

TEST(GraspQuality, RejectsBadGrasps)
{
  const GraspQuality q = quality(can());
  Grasp nan_position = canSideGrasp();
  nan_position.position.x() = std::numeric_limits<float>::quiet_NaN();
  EXPECT_NE(errorMessage<pcl_grasp::InputError>([&] { q.evaluate(nan_position); })
                .find("GraspQuality: the grasp's position is not finite"),
            std::string::npos);

  Grasp infinite_frame = canSideGrasp();
  infinite_frame.frame(1, 2) = std::numeric_limits<float>::infinity();
  EXPECT_THROW(q.evaluate(infinite_frame), pcl_grasp::InputError);

  Grasp skewed = canSideGrasp();
  skewed.frame.col(1) = Eigen::Vector3f(0.5f, 1.f, 0.f);
  EXPECT_NE(errorMessage<pcl_grasp::InputError>([&] { q.evaluate(skewed); }).find("orthonormal"),
            std::string::npos);

  Grasp scaled = canSideGrasp();
  scaled.frame *= 2.f;
  EXPECT_THROW(q.evaluate(scaled), pcl_grasp::InputError);

  Grasp negative_width = canSideGrasp();
  negative_width.width = -0.01f;
  EXPECT_NE(errorMessage<pcl_grasp::InputError>([&] { q.evaluate(negative_width); }).find("width"),
            std::string::npos);

  Grasp infeasible = canSideGrasp();
  infeasible.feasible = false;  // still checked
  EXPECT_TRUE(q.evaluate(infeasible).success);
}

TEST(GraspQuality, RejectsParametersOutOfRange)
{
  auto rejected = [](void (*change)(GraspQuality::Parameters&), const std::string& field) {
    GraspQuality::Parameters parameters;
    change(parameters);
    const std::string message =
        errorMessage<pcl_grasp::ParameterError>([&] { GraspQuality{parameters}; });
    EXPECT_EQ(message.rfind("GraspQuality: " + field, 0), 0u) << "'" << message << "'";
    GraspQuality q;
    EXPECT_THROW(q.setParameters(parameters), pcl_grasp::ParameterError) << field;
  };
  rejected([](GraspQuality::Parameters& p) { p.friction_coefficient = 0.f; },
           "friction_coefficient");
  rejected([](GraspQuality::Parameters& p) { p.friction_coefficient = NAN; },
           "friction_coefficient");
  rejected([](GraspQuality::Parameters& p) { p.approach_margin = -0.01f; }, "approach_margin");
  rejected([](GraspQuality::Parameters& p) { p.opening_clearance = INFINITY; },
           "opening_clearance");
  rejected([](GraspQuality::Parameters& p) { p.fingertip_reach = -0.001f; }, "fingertip_reach");
  rejected([](GraspQuality::Parameters& p) { p.fingertip_reach = 0.04f; }, "fingertip_reach");
  rejected([](GraspQuality::Parameters& p) { p.finger_thickness = 0.f; }, "finger_thickness");
  rejected([](GraspQuality::Parameters& p) { p.palm_thickness = -1.f; }, "palm_thickness");
  rejected([](GraspQuality::Parameters& p) { p.collision_tolerance = -1e-3f; },
           "collision_tolerance");
  rejected([](GraspQuality::Parameters& p) { p.collision_tolerance = 0.005f; },
           "collision_tolerance");

  GraspQuality q;
  const GraspQuality::Parameters before = q.getParameters();
  GraspQuality::Parameters bad;
  bad.approach_margin = -1.f;
  EXPECT_THROW(q.setParameters(bad), pcl_grasp::ParameterError);
  EXPECT_EQ(q.getParameters().approach_margin, before.approach_margin);
}

TEST(GraspQuality, RejectsGrippersOutOfRange)
{
  GraspQuality q;
  GripperModel no_opening;
  no_opening.max_opening = 0.f;
  EXPECT_THROW(q.setGripper(no_opening), pcl_grasp::ParameterError);

  // fingertip_reach (0.01) must stay below the fingers' length.
  GripperModel stubby;
  stubby.finger_depth = 0.01f;
  EXPECT_NE(errorMessage<pcl_grasp::ParameterError>([&] { q.setGripper(stubby); })
                .find("GraspQuality: fingertip_reach"),
            std::string::npos);
  EXPECT_EQ(q.getGripper().finger_depth, GripperModel{}.finger_depth);
}

namespace
{
using pcl_grasp::quality_detail::Box;
using pcl_grasp::quality_detail::Triangle;

Eigen::Vector3d
uniform(std::mt19937& rng, double lo, double hi)
{
  std::uniform_real_distribution<double> u(lo, hi);
  return {u(rng), u(rng), u(rng)};
}

/** The mesh's triangles in double precision and the tree over their bounds, as setMesh builds
 * them. */
void
indexTriangles(const TriangleMesh& mesh, std::vector<Triangle>& triangles,
               pcl_grasp::quality_detail::TriangleTree& tree)
{
  std::vector<Eigen::Vector3f> lo, hi;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3f a = mesh.vertices[t[0]], b = mesh.vertices[t[1]],
                          c = mesh.vertices[t[2]];
    triangles.push_back({a.cast<double>(), b.cast<double>(), c.cast<double>()});
    lo.push_back(a.cwiseMin(b).cwiseMin(c));
    hi.push_back(a.cwiseMax(b).cwiseMax(c));
  }
  tree.build(lo, hi);
}

/** A random rotation (from a random unit quaternion). */
Eigen::Matrix3d
randomRotation(std::mt19937& rng)
{
  std::normal_distribution<double> n;
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}
}  // namespace

TEST(GraspQualityGeometry, SeparatingAxesAgreeWithClipping)
{
  std::mt19937 rng(7);
  const Box box{Eigen::Vector3d(-0.3, -0.1, -0.5), Eigen::Vector3d(0.4, 0.2, 0.5)};
  int overlapping = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Eigen::Vector3d centre = uniform(rng, -1.0, 1.0);
    const Triangle triangle = {centre + uniform(rng, -0.4, 0.4), centre + uniform(rng, -0.4, 0.4),
                               centre + uniform(rng, -0.4, 0.4)};
    const bool by_axes = pcl_grasp::quality_detail::triangleOverlapsBox(triangle, box);
    const bool by_clipping = pcl_grasp::quality_detail::clipToBox(triangle, box).size > 0;
    ASSERT_EQ(by_axes, by_clipping) << "trial " << trial;
    overlapping += by_axes;
  }
  // Both outcomes were exercised.
  EXPECT_GT(overlapping, 1000);
  EXPECT_LT(overlapping, 19000);
}

TEST(GraspQualityGeometry, TreeFindsWhatBruteForceFinds)
{
  // A fine sphere (30k triangles); boxes of gripper sizes, turned and placed at random.
  const TriangleMesh mesh = pcl_grasp::synthetic::makeSphere(0.04f, 150, 100);
  std::vector<Triangle> triangles;
  pcl_grasp::quality_detail::TriangleTree tree;
  indexTriangles(mesh, triangles, tree);

  std::mt19937 rng(3);
  int hits = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Eigen::Matrix3d rotation = randomRotation(rng);
    const Eigen::Vector3d origin = uniform(rng, -0.05, 0.05) + Eigen::Vector3d(0.0, 0.0, 0.04);
    const Eigen::Vector3d half = uniform(rng, 0.002, 0.06);
    const Box box{-half, half};
    auto local = [&](int i) {
      Triangle l;
      for (int k = 0; k < 3; ++k)
        l[k] = rotation.transpose() * (triangles[i][k] - origin);
      return l;
    };

    // Every triangle that overlaps is visited.
    std::vector<int> expected, visited;
    double expected_first = std::numeric_limits<double>::infinity();
    for (int i = 0; i < static_cast<int>(triangles.size()); ++i) {
      const pcl_grasp::quality_detail::Polygon inside =
          pcl_grasp::quality_detail::clipToBox(local(i), box);
      if (inside.size == 0)
        continue;
      expected.push_back(i);
      for (int k = 0; k < inside.size; ++k)
        expected_first = std::min(expected_first, inside.points[k].x());
    }
    tree.query(box, rotation, origin, [&](int i) { visited.push_back(i); });
    std::sort(visited.begin(), visited.end());
    EXPECT_TRUE(std::includes(visited.begin(), visited.end(), expected.begin(), expected.end()))
        << "trial " << trial;
    hits += !expected.empty();

    // The pruned search for the least x inside the box finds the same least x.
    double first = std::numeric_limits<double>::infinity();
    tree.queryBest(
        box, rotation, origin, [](const Eigen::Vector3d& l, const Eigen::Vector3d&) { return l.x(); },
        [&] { return first; },
        [&](int i) {
          const pcl_grasp::quality_detail::Polygon inside =
              pcl_grasp::quality_detail::clipToBox(local(i), box);
          for (int k = 0; k < inside.size; ++k)
            first = std::min(first, inside.points[k].x());
        });
    EXPECT_EQ(first, expected_first) << "trial " << trial;
  }
  EXPECT_GT(hits, 20);
}

TEST(GraspQualityGeometry, RayParityTellsInsideFromOutside)
{
  const TriangleMesh mesh = pcl_grasp::synthetic::makeSphere(0.04f, 24, 12);
  std::vector<Triangle> triangles;
  pcl_grasp::quality_detail::TriangleTree tree;
  indexTriangles(mesh, triangles, tree);
  const Eigen::Vector3d direction = Eigen::Vector3d(0.5773, 0.6234, 0.5272).normalized();
  auto crossings = [&](const Eigen::Vector3d& point) {
    int count = 0;
    tree.queryRay(point, direction, [&](int i) {
      count += pcl_grasp::quality_detail::rayCrossesTriangle(point, direction, triangles[i]);
    });
    return count;
  };
  EXPECT_EQ(crossings({0.0, 0.0, 0.04}), 1);
  EXPECT_EQ(crossings({0.01, -0.02, 0.03}), 1);
  const Eigen::Vector3d centre(0.0, 0.0, 0.04);
  EXPECT_EQ(crossings(centre - 0.2 * direction), 2);  // enters and leaves
  EXPECT_EQ(crossings(centre + 0.2 * direction), 0);
}

TEST(GraspQuality, SceneCheckJoinsTheVerdictWhenASceneIsSet)
{
  GraspQuality q = quality(can());
  const Grasp grasp = canSideGrasp();
  const GraspVerdict alone = q.evaluate(grasp);
  ASSERT_EQ(alone.checks.size(), 5u);
  ASSERT_TRUE(alone.success);
  EXPECT_THROW(q.checkScene(grasp), pcl_grasp::InputError);

  // A neighbour's points in the palm's sweep, 12 cm behind the gripping point.
  auto points = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (int i = 0; i < 5; ++i)
    points->push_back(pcl::PointXYZ(-0.12f, 0.01f * i, 0.5f * kCanHeight));
  auto scene = std::make_shared<pcl_grasp::SceneCollisionCheck>();
  scene->setGripper(longFingers());
  scene->setObstacles(points, std::vector<int>(points->size(), 2));
  q.setScene(scene);
  const GraspVerdict verdict = q.evaluate(grasp);
  ASSERT_EQ(verdict.checks.size(), 6u);
  EXPECT_FALSE(verdict.success);
  const auto& check = verdict.check("scene");
  EXPECT_FALSE(check.passed);
  EXPECT_EQ(check.unit, "points");
  EXPECT_EQ(check.value, 5.0);
  EXPECT_EQ(check.detail, "the palm meets 5 points of object 2");
  EXPECT_EQ(verdict.failedChecks(), std::vector<std::string>{"scene"});

  q.setScene(scene, 2);  // the points are the grasped object's own
  EXPECT_TRUE(q.evaluate(grasp).success);
  EXPECT_TRUE(q.checkScene(grasp).passed);
  q.setScene(nullptr);
  EXPECT_EQ(q.evaluate(grasp).checks.size(), 5u);
}
