#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/grasping/grasp_estimator.h>
#include <pcl_grasp/grasping/grasp_planner.h>
#include <pcl_grasp/synthetic/household_objects.h>

#include <gtest/gtest.h>

#include "grasp_test_helpers.h"

#include <algorithm>
#include <cstdio>
#include <string>

using pcl_grasp::Grasp;
using pcl_grasp::GraspPlan;
using pcl_grasp::GraspPlanner;
using pcl_grasp_test::alignedSample;
using pcl_grasp_test::angleDeg;

namespace
{
bool
startsWith(const std::string& text, const std::string& prefix)
{
  return text.rfind(prefix, 0) == 0;
}

class FixedGrasp : public pcl_grasp::GraspEstimator
{
public:
  std::string
  name() const override
  {
    return "test_fixed";
  }
  Grasp
  estimate(const pcl_grasp::GraspRequest&) override
  {
    Grasp grasp;
    grasp.position = Eigen::Vector3f(1.f, 2.f, 3.f);
    grasp.strategy = name();
    grasp.score = 0.25f;
    return grasp;
  }
};
}  // namespace

TEST(GraspEstimatorRegistry, ListsTheBuiltIns)
{
  const auto names = pcl_grasp::graspEstimatorNames();
  for (const char* name : {"bottle_side", "hough_handle", "mug_handle", "plate_rim"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
    EXPECT_EQ(pcl_grasp::makeGraspEstimator(name)->name(), name);
  }
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
}

TEST(GraspEstimatorRegistry, UnknownNameListsTheKnownOnes)
{
  try {
    pcl_grasp::makeGraspEstimator("no_such_grasp");
    FAIL() << "no error";
  }
  catch (const pcl_grasp::ParameterError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("\"no_such_grasp\""), std::string::npos) << message;
    for (const char* name : {"bottle_side", "hough_handle", "mug_handle", "plate_rim"})
      EXPECT_NE(message.find(name), std::string::npos) << message;
  }
  EXPECT_THROW(pcl_grasp::registerGraspEstimator("", [] { return nullptr; }),
               pcl_grasp::ParameterError);
}

TEST(GraspPlanner, UnknownEstimatorNameIsAParameterError)
{
  GraspPlan plan = GraspPlan::defaults();
  plan.strategies["bottle"] = {"bottle_side", "no_such_grasp"};
  try {
    GraspPlanner planner(plan);
    FAIL() << "no error";
  }
  catch (const pcl_grasp::ParameterError& error) {
    EXPECT_NE(std::string(error.what()).find("plate_rim"), std::string::npos) << error.what();
  }
  plan = GraspPlan::defaults();
  plan.strategies["plate"] = {};
  EXPECT_THROW(GraspPlanner{plan}, pcl_grasp::ParameterError);
}

TEST(GraspPlanner, DefaultsFollowThePaper)
{
  const GraspPlan plan = GraspPlan::defaults();
  EXPECT_EQ(plan.strategies.at("bottle"), std::vector<std::string>{"bottle_side"});
  EXPECT_EQ(plan.strategies.at("plate"), (std::vector<std::string>{"plate_rim", "bottle_side"}));
  EXPECT_EQ(plan.strategies.at("mug"),
            (std::vector<std::string>{"mug_handle", "hough_handle", "bottle_side"}));
  EXPECT_EQ(plan.strategies.at("unknown"), std::vector<std::string>{"bottle_side"});
}

TEST(GraspPlanner, MugOnAGlassFallsBackWithAWarning)
{
  const auto object = alignedSample(pcl_grasp::synthetic::makeGlass());
  GraspPlanner planner;
  const Grasp grasp = planner.plan(object.cloud, "mug");
  EXPECT_EQ(grasp.strategy, "bottle_side");
  EXPECT_EQ(grasp.object_class, "mug");
  EXPECT_TRUE(grasp.feasible);
  ASSERT_EQ(grasp.warnings.size(), 2u);
  EXPECT_TRUE(startsWith(grasp.warnings[0], "mug_handle: no handle found (")) << grasp.warnings[0];
  EXPECT_NE(grasp.warnings[0].find("; fell back to hough_handle"), std::string::npos);
  EXPECT_TRUE(startsWith(grasp.warnings[1], "hough_handle: ")) << grasp.warnings[1];
  EXPECT_NE(grasp.warnings[1].find("; fell back to bottle_side"), std::string::npos);
}

TEST(GraspPlanner, BottleWiderThanTheGripperIsFlaggedInfeasible)
{
  pcl_grasp::synthetic::BottleParameters bottle;
  bottle.body_radius = 0.05f;
  const auto object = alignedSample(pcl_grasp::synthetic::makeBottle(bottle));
  GraspPlanner planner;
  const Grasp grasp = planner.plan(object.cloud, "bottle");
  EXPECT_FALSE(grasp.feasible);
  EXPECT_EQ(grasp.strategy, "bottle_side");
  ASSERT_EQ(grasp.warnings.size(), 1u);
  EXPECT_TRUE(startsWith(grasp.warnings[0], "bottle_side: ")) << grasp.warnings[0];
  EXPECT_NE(grasp.warnings[0].find("max_opening"), std::string::npos);
}

TEST(GraspPlanner, InfeasiblePlateRimFallsBackToTheNextStrategy)
{
  const auto object = alignedSample(pcl_grasp::synthetic::makePlate(), 20000);
  GraspPlan plan = GraspPlan::defaults();
  plan.strategies["plate"] = {"plate_rim", "test_fixed"};
  pcl_grasp::registerGraspEstimator("test_fixed", [] { return std::make_shared<FixedGrasp>(); });
  plan.gripper.max_opening = 0.002f;  // thinner than the 4 mm rim
  GraspPlanner planner(plan);
  const Grasp grasp = planner.plan(object.cloud, "plate");
  EXPECT_EQ(grasp.strategy, "test_fixed");
  ASSERT_EQ(grasp.warnings.size(), 1u);
  EXPECT_TRUE(startsWith(grasp.warnings[0], "plate_rim: the rim is ")) << grasp.warnings[0];
  EXPECT_NE(grasp.warnings[0].find("; fell back to test_fixed"), std::string::npos);
}

TEST(GraspPlanner, UsesACustomRegisteredEstimator)
{
  pcl_grasp::registerGraspEstimator("test_fixed", [] { return std::make_shared<FixedGrasp>(); });
  GraspPlan plan;
  plan.strategies["unknown"] = {"test_fixed"};
  GraspPlanner planner(plan);
  auto cloud = std::make_shared<pcl_grasp_test::XYZCloud>();
  cloud->push_back({0.f, 0.f, 0.f});
  // An unlisted class takes the "unknown" entry; the grasp carries the requested class.
  const Grasp grasp = planner.plan(cloud, "bottle");
  EXPECT_EQ(grasp.strategy, "test_fixed");
  EXPECT_EQ(grasp.object_class, "bottle");
  EXPECT_TRUE(grasp.position.isApprox(Eigen::Vector3f(1.f, 2.f, 3.f)));
}

TEST(GraspPlanner, EveryStrategyFailingIsAnInputErrorListingThem)
{
  GraspPlanner planner;
  auto cloud = std::make_shared<pcl_grasp_test::XYZCloud>();
  cloud->push_back({0.f, 0.f, 0.f});
  try {
    planner.plan(cloud, "mug");
    FAIL() << "no error";
  }
  catch (const pcl_grasp::InputError& error) {
    const std::string message = error.what();
    for (const char* name : {"mug_handle: ", "hough_handle: ", "bottle_side: "})
      EXPECT_NE(message.find(name), std::string::npos) << message;
  }
  EXPECT_THROW(planner.plan(nullptr, "mug"), pcl_grasp::InputError);
}

// The frame round trip: a rotated and translated input gives the same grasp, rotated and
// translated, once each is taken back through its own alignment's inverse.
TEST(GraspPlanner, RotatedAndTranslatedInputGivesTheSameGraspMoved)
{
  pcl_grasp::synthetic::MugParameters mug_parameters;
  mug_parameters.handle_angle_rad = 0.4f;
  const auto mug = pcl_grasp::synthetic::makeMug(mug_parameters);
  const Eigen::Affine3f pose =
      Eigen::Translation3f(0.3f, -0.2f, 0.8f) *
      Eigen::AngleAxisf(1.1f, Eigen::Vector3f(0.3f, -0.5f, 0.8f).normalized());
  GraspPlanner planner;
  for (const char* object_class : {"mug", "bottle", "plate"}) {
    const auto plain = alignedSample(mug, 5000);
    const auto moved = alignedSample(mug, 5000, pose);
    const Grasp expected = planner.plan(plain.cloud, object_class).transformed(pose * plain.to_input);
    const Grasp actual = planner.plan(moved.cloud, object_class).transformed(moved.to_input);
    const double position_error = (actual.position - expected.position).norm();
    std::printf("%s: round trip position error %.4f mm, approach %.4f deg, closing %.4f deg\n",
                object_class, 1e3 * position_error, angleDeg(actual.approach(), expected.approach()),
                angleDeg(actual.closing(), expected.closing()));
    EXPECT_LT(position_error, 1e-4) << object_class;
    EXPECT_LT(angleDeg(actual.approach(), expected.approach()), 0.1) << object_class;
    EXPECT_LT(angleDeg(actual.closing(), expected.closing()), 0.1) << object_class;
    EXPECT_NEAR(actual.width, expected.width, 1e-4f) << object_class;
    EXPECT_EQ(actual.strategy, expected.strategy);
    EXPECT_TRUE(pcl_grasp_test::isRotation(actual.frame));
  }
}

namespace
{
/** Obstacle points filling a box (a neighbour standing in the way), in the aligned frame. */
pcl::PointCloud<pcl::PointXYZ>::Ptr
blockOfPoints(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, float step = 0.005f)
{
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (float x = lo.x(); x <= hi.x(); x += step)
    for (float y = lo.y(); y <= hi.y(); y += step)
      for (float z = lo.z(); z <= hi.z(); z += step)
        cloud->push_back(pcl::PointXYZ(x, y, z));
  return cloud;
}
}  // namespace

TEST(GraspPlanner, SceneRejectsACollidingGraspAndTakesTheNextCandidate)
{
  const auto bottle = alignedSample(pcl_grasp::synthetic::makeObject("bottle"));
  const Eigen::Vector3f sensor(-1.f, 0.f, 0.5f);  // the first choice approaches along +X
  GraspPlanner planner;
  const Grasp free = planner.plan(bottle.cloud, "bottle", sensor);
  ASSERT_TRUE(free.feasible);
  ASSERT_LT(angleDeg(free.approach(), Eigen::Vector3f::UnitX()), 1.0);

  // A neighbour right behind the palm of the first choice (on the sensor's side).
  auto check = std::make_shared<pcl_grasp::SceneCollisionCheck>();
  check->setObstacles(blockOfPoints({-0.16f, -0.03f, 0.f}, {-0.12f, 0.03f, 0.2f}));
  ASSERT_TRUE(check->check(free).collides);
  pcl_grasp::GraspScene scene;
  scene.check = check;
  const Grasp around = planner.plan(bottle.cloud, "bottle", sensor, scene);
  EXPECT_TRUE(around.feasible);
  EXPECT_EQ(around.strategy, "bottle_side");
  EXPECT_FALSE(check->check(around).collides);
  // The first choice and both 30-degree turns meet the neighbour; the palm of the 60-degree turn
  // passes beside it.
  EXPECT_NEAR(angleDeg(around.approach(), free.approach()), 60.0, 0.5);
  ASSERT_EQ(around.warnings.size(), 4u);
  for (int k = 0; k < 3; ++k)
    EXPECT_TRUE(startsWith(around.warnings[k], "bottle_side: scene: the palm meets"))
        << around.warnings[k];
  EXPECT_EQ(around.warnings[3], "bottle_side: approached 60 deg about the vertical from the first "
                                "choice");
}

TEST(GraspPlanner, SceneWhereEveryCandidateCollidesGivesAnInfeasibleGrasp)
{
  const auto bottle = alignedSample(pcl_grasp::synthetic::makeObject("bottle"));
  auto check = std::make_shared<pcl_grasp::SceneCollisionCheck>();
  // The table plane above the grasp height: nothing clears it.
  check->setSupportPlane(Eigen::Vector4f(0.f, 0.f, 1.f, -0.3f));
  pcl_grasp::GraspScene scene;
  scene.check = check;
  GraspPlanner planner;
  const Grasp grasp = planner.plan(bottle.cloud, "bottle", Eigen::Vector3f(-1.f, 0.f, 0.5f), scene);
  EXPECT_FALSE(grasp.feasible);
  ASSERT_EQ(grasp.warnings.size(), 1u);
  EXPECT_TRUE(startsWith(grasp.warnings[0], "bottle_side: scene: every candidate collides ("))
      << grasp.warnings[0];
}

TEST(GraspPlanner, SceneToSceneAndIgnoredOwnerApply)
{
  const auto bottle = alignedSample(pcl_grasp::synthetic::makeObject("bottle"));
  const Eigen::Vector3f sensor(-1.f, 0.f, 0.5f);
  GraspPlanner planner;
  const Grasp free = planner.plan(bottle.cloud, "bottle", sensor);
  // The same neighbour, but in a scene frame shifted by 1 m along X, owned by object 7.
  auto block = blockOfPoints({0.84f, -0.03f, 0.f}, {0.88f, 0.03f, 0.2f});
  auto check = std::make_shared<pcl_grasp::SceneCollisionCheck>();
  check->setObstacles(block, std::vector<int>(block->size(), 7));
  pcl_grasp::GraspScene scene;
  scene.check = check;
  scene.to_scene.translation() = Eigen::Vector3f(1.f, 0.f, 0.f);
  EXPECT_FALSE(planner.plan(bottle.cloud, "bottle", sensor, scene).approach().isApprox(
      free.approach(), 1e-4f));
  scene.ignore_owner = 7;
  const Grasp ignored = planner.plan(bottle.cloud, "bottle", sensor, scene);
  EXPECT_TRUE(ignored.approach().isApprox(free.approach(), 1e-6f));
  EXPECT_TRUE(ignored.warnings.empty());
}
