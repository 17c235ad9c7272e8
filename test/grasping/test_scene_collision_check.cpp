#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/grasping/gripper_shape.h>
#include <pcl_grasp/grasping/scene_collision_check.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace
{
using pcl_grasp::Grasp;
using pcl_grasp::GripperModel;
using pcl_grasp::GripperShape;
using pcl_grasp::SceneCollisionCheck;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;

/** A horizontal grasp at (0, 0, 0.1) approached along +X, closing along Y, width 6 cm. */
Grasp
sideGrasp()
{
  Grasp grasp;
  grasp.position = Eigen::Vector3f(0.f, 0.f, 0.1f);
  grasp.frame = Grasp::makeFrame(Eigen::Vector3f::UnitX(), Eigen::Vector3f::UnitY());
  grasp.width = 0.06f;
  return grasp;
}

Cloud::Ptr
cloudOf(const std::vector<Eigen::Vector3f>& points)
{
  auto cloud = std::make_shared<Cloud>();
  for (const auto& p : points) {
    pcl::PointXYZ q;
    q.getVector3fMap() = p;
    cloud->push_back(q);
  }
  return cloud;
}

TEST(GripperShape, SweptBoxesAreTheOpenGripperStretchedBack)
{
  const GripperModel gripper;
  const GripperShape::Parameters parameters;
  const Grasp grasp = sideGrasp();
  const GripperShape shape = GripperShape::swept(grasp, gripper, parameters);
  const float sweep = gripper.finger_depth + parameters.approach_margin;
  const float tip = parameters.fingertip_reach, root = tip - gripper.finger_depth;
  const float open = std::min(gripper.max_opening, grasp.width + parameters.opening_clearance);
  // Finger on +closing: x in [root - sweep, tip], y in [open / 2, open / 2 + thickness].
  const auto& finger = shape.fingers[1];
  EXPECT_NEAR(finger.centre.x() - finger.half_extents.x(), root - sweep, 1e-6f);
  EXPECT_NEAR(finger.centre.x() + finger.half_extents.x(), tip, 1e-6f);
  EXPECT_NEAR(finger.centre.y() - finger.half_extents.y(), 0.5f * open, 1e-6f);
  EXPECT_NEAR(finger.centre.y() + finger.half_extents.y(),
              0.5f * open + parameters.finger_thickness, 1e-6f);
  EXPECT_NEAR(finger.half_extents.z(), 0.5f * gripper.finger_width, 1e-6f);
  // Palm: x in [root - palm_depth - sweep, root].
  EXPECT_NEAR(shape.palm.centre.x() - shape.palm.half_extents.x(),
              root - gripper.palm_depth - sweep, 1e-6f);
  EXPECT_NEAR(shape.palm.centre.x() + shape.palm.half_extents.x(), root, 1e-6f);
  EXPECT_TRUE(shape.arrow_start.isApprox(grasp.position - sweep * Eigen::Vector3f::UnitX()));
  // Drawn closed at the grasp, the same fingers stand at the width without the sweep.
  const GripperShape closed = GripperShape::fromGrasp(grasp, gripper, parameters);
  EXPECT_NEAR(closed.fingers[1].centre.y() - closed.fingers[1].half_extents.y(), 0.03f, 1e-6f);
  EXPECT_NEAR(closed.fingers[1].centre.x() - closed.fingers[1].half_extents.x(), root, 1e-6f);
}

TEST(SceneCollisionCheck, NothingAroundIsClear)
{
  SceneCollisionCheck check;
  check.setObstacles(cloudOf({{1.f, 1.f, 1.f}, {-1.f, 0.5f, 0.2f}}));
  const auto result = check.check(sideGrasp());
  EXPECT_FALSE(result.collides);
  EXPECT_EQ(result.describe(), "clear");
}

TEST(SceneCollisionCheck, PointsInThePalmsPathCollideUnlessTheirOwnerIsIgnored)
{
  SceneCollisionCheck check;
  // 4 points 8 cm behind the gripping point, on the palm's sweep (the palm spans x in
  // [-0.09, -0.03] at the grasp, swept back to -0.15).
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 4; ++i)
    points.emplace_back(-0.08f, 0.01f * i, 0.1f);
  check.setObstacles(cloudOf(points), {3, 3, 3, 3});
  const auto hit = check.check(sideGrasp());
  EXPECT_TRUE(hit.collides);
  EXPECT_FALSE(hit.plane);
  EXPECT_EQ(hit.part, "the palm");
  EXPECT_EQ(hit.points, 4u);
  EXPECT_EQ(hit.owner, 3);
  EXPECT_EQ(hit.describe(), "the palm meets 4 points of object 3");
  EXPECT_FALSE(check.check(sideGrasp(), Eigen::Isometry3f::Identity(), 3).collides);
  EXPECT_TRUE(check.check(sideGrasp(), Eigen::Isometry3f::Identity(), 2).collides);
}

TEST(SceneCollisionCheck, FewerThanMinPointsOrWithinTheToleranceDoNotCollide)
{
  SceneCollisionCheck check;
  check.setObstacles(cloudOf({{-0.08f, 0.f, 0.1f}, {-0.08f, 0.01f, 0.1f}}));
  EXPECT_FALSE(check.check(sideGrasp()).collides);  // 2 < min_points = 3
  auto parameters = check.getParameters();
  parameters.min_points = 2;
  check.setParameters(parameters);
  EXPECT_TRUE(check.check(sideGrasp()).collides);
  // Just inside the palm's upper face (z = 0.12), by less than the tolerance.
  check.setObstacles(cloudOf({{-0.08f, 0.f, 0.119f}, {-0.08f, 0.01f, 0.119f}}));
  EXPECT_FALSE(check.check(sideGrasp()).collides);
  check.setObstacles(cloudOf({{-0.08f, 0.f, 0.115f}, {-0.08f, 0.01f, 0.115f}}));
  EXPECT_TRUE(check.check(sideGrasp()).collides);
}

TEST(SceneCollisionCheck, BelowTheSupportPlaneCollides)
{
  SceneCollisionCheck check;
  // The palm's lower face is at z = 0.1 - 0.02 = 0.08.
  check.setSupportPlane(Eigen::Vector4f(0.f, 0.f, 1.f, -0.05f));
  EXPECT_FALSE(check.check(sideGrasp()).collides);
  check.setSupportPlane(Eigen::Vector4f(0.f, 0.f, 2.f, -0.2f));  // z = 0.1, scaled
  const auto hit = check.check(sideGrasp());
  EXPECT_TRUE(hit.collides);
  EXPECT_TRUE(hit.plane);
  EXPECT_EQ(hit.part, "the finger on the -closing side");  // fingers first: both reach 0.01 below
  EXPECT_NEAR(hit.depth, 0.01f, 1e-5f);
  EXPECT_NE(hit.describe().find("meets the table plane"), std::string::npos);
  check.setSupportPlane(std::nullopt);
  EXPECT_FALSE(check.check(sideGrasp()).collides);
  EXPECT_THROW(check.setSupportPlane(Eigen::Vector4f::Zero()), pcl_grasp::InputError);
}

TEST(SceneCollisionCheck, GraspToSceneMovesTheGrasp)
{
  SceneCollisionCheck check;
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 5; ++i)
    points.emplace_back(1.f - 0.08f, 0.01f * i, 0.1f);
  check.setObstacles(cloudOf(points));
  EXPECT_FALSE(check.check(sideGrasp()).collides);
  Eigen::Isometry3f shift = Eigen::Isometry3f::Identity();
  shift.translation() = Eigen::Vector3f(1.f, 0.f, 0.f);
  EXPECT_TRUE(check.check(sideGrasp(), shift).collides);
}

TEST(SceneCollisionCheck, AgreesWithAPlainLoopOverTheSweptBoxes)
{
  std::mt19937 random(11);
  std::uniform_real_distribution<float> coordinate(-0.25f, 0.25f);
  std::vector<Eigen::Vector3f> points(3000);
  for (auto& p : points)
    p = Eigen::Vector3f(coordinate(random), coordinate(random), coordinate(random));
  SceneCollisionCheck::Parameters parameters;
  parameters.min_points = 1;
  SceneCollisionCheck check(parameters);
  check.setObstacles(cloudOf(points));
  std::uniform_real_distribution<float> angle(-3.f, 3.f);
  int collisions = 0;
  for (int trial = 0; trial < 100; ++trial) {
    Grasp grasp;
    grasp.position = Eigen::Vector3f(coordinate(random), coordinate(random), coordinate(random));
    grasp.frame = Eigen::AngleAxisf(angle(random), Eigen::Vector3f(coordinate(random), 0.1f,
                                                                   coordinate(random))
                                                       .normalized())
                      .toRotationMatrix();
    grasp.width = 0.02f + 0.0005f * trial;
    const GripperShape shape = GripperShape::swept(grasp, check.getGripper(), parameters.shape);
    // The first part holding a point, each box shrunk by the tolerance.
    int expected_part = -1;
    std::size_t expected_count = 0;
    const pcl_grasp::OrientedBox* parts[3] = {&shape.fingers[0], &shape.fingers[1], &shape.palm};
    for (int k = 0; k < 3 && expected_part < 0; ++k) {
      std::size_t count = 0;
      for (const auto& p : points) {
        const Eigen::Vector3f local = parts[k]->rotation.transpose() * (p - parts[k]->centre);
        if ((local.cwiseAbs().array() < parts[k]->half_extents.array() - parameters.tolerance)
                .all())
          ++count;
      }
      if (count > 0) {
        expected_part = k;
        expected_count = count;
      }
    }
    const auto hit = check.check(grasp);
    ASSERT_EQ(hit.collides, expected_part >= 0) << "trial " << trial;
    if (hit.collides) {
      ++collisions;
      EXPECT_EQ(hit.points, expected_count) << "trial " << trial;
    }
  }
  EXPECT_GT(collisions, 10);
  EXPECT_LT(collisions, 100);
}

TEST(SceneCollisionCheck, FarApartObstaclesStillFitTheGrid)
{
  SceneCollisionCheck check;
  std::vector<Eigen::Vector3f> points = {{1e6f, 1e6f, 1e6f}, {-1e6f, -1e6f, -1e6f}};
  for (int i = 0; i < 4; ++i)
    points.emplace_back(-0.08f, 0.01f * i, 0.1f);
  points.emplace_back(std::nanf(""), 0.f, 0.f);
  check.setObstacles(cloudOf(points));
  EXPECT_EQ(check.getObstacleCount(), 6u);
  EXPECT_TRUE(check.check(sideGrasp()).collides);
}

TEST(SceneCollisionCheck, RejectsBadInput)
{
  SceneCollisionCheck check;
  EXPECT_THROW(check.setObstacles(cloudOf({{0.f, 0.f, 0.f}}), {1, 2}), pcl_grasp::InputError);
  Grasp grasp = sideGrasp();
  grasp.width = std::nanf("");
  EXPECT_THROW(check.check(grasp), pcl_grasp::InputError);
  SceneCollisionCheck::Parameters parameters;
  parameters.min_points = 0;
  EXPECT_THROW(check.setParameters(parameters), pcl_grasp::ParameterError);
  parameters = {};
  parameters.tolerance = 0.5f;
  EXPECT_THROW(check.setParameters(parameters), pcl_grasp::ParameterError);
}

}  // namespace
