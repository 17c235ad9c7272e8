#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/grasping/grasp.h>
#include <pcl_grasp/grasping/gripper_model.h>

#include <gtest/gtest.h>

#include "grasp_test_helpers.h"

#include <limits>

using pcl_grasp::Grasp;
using pcl_grasp_test::isRotation;

TEST(Grasp, MakeFrameIsRightHandedAndKeepsApproach)
{
  const Eigen::Matrix3f frame =
      Grasp::makeFrame(Eigen::Vector3f(2.f, 0.f, 0.f), Eigen::Vector3f(1.f, 3.f, 0.f));
  EXPECT_TRUE(isRotation(frame));
  EXPECT_TRUE(frame.col(0).isApprox(Eigen::Vector3f::UnitX()));
  // Closing made orthogonal to approach keeps its sign: (1, 3, 0) -> +Y.
  EXPECT_TRUE(frame.col(1).isApprox(Eigen::Vector3f::UnitY()));
  EXPECT_TRUE(frame.col(2).isApprox(Eigen::Vector3f::UnitZ()));
}

TEST(Grasp, MakeFrameRejectsZeroNonFiniteAndParallel)
{
  const Eigen::Vector3f x = Eigen::Vector3f::UnitX();
  EXPECT_THROW(Grasp::makeFrame(Eigen::Vector3f::Zero(), x), pcl_grasp::InputError);
  EXPECT_THROW(Grasp::makeFrame(x, Eigen::Vector3f::Zero()), pcl_grasp::InputError);
  EXPECT_THROW(Grasp::makeFrame(x, -3.f * x), pcl_grasp::InputError);
  EXPECT_THROW(
      Grasp::makeFrame(Eigen::Vector3f(std::numeric_limits<float>::quiet_NaN(), 0.f, 1.f), x),
      pcl_grasp::InputError);
}

TEST(Grasp, TransformedMapsPositionAndFrame)
{
  Grasp grasp;
  grasp.position = Eigen::Vector3f(1.f, 2.f, 3.f);
  grasp.frame = Grasp::makeFrame(Eigen::Vector3f(0.f, 1.f, 0.f), Eigen::Vector3f(0.f, 0.f, 1.f));
  grasp.width = 0.03f;
  grasp.strategy = "bottle_side";
  const Eigen::Affine3f transform = Eigen::Translation3f(0.5f, -1.f, 2.f) *
                                    Eigen::AngleAxisf(0.5f * float(M_PI), Eigen::Vector3f::UnitZ());
  const Grasp moved = grasp.transformed(transform);
  // 90 degrees about Z: (x, y, z) -> (-y, x, z), then the translation.
  EXPECT_TRUE(moved.position.isApprox(Eigen::Vector3f(-2.f + 0.5f, 1.f - 1.f, 3.f + 2.f)));
  EXPECT_TRUE(moved.approach().isApprox(-Eigen::Vector3f::UnitX()));
  EXPECT_TRUE(moved.closing().isApprox(Eigen::Vector3f::UnitZ()));
  EXPECT_TRUE(isRotation(moved.frame));
  EXPECT_EQ(moved.width, grasp.width);
  EXPECT_EQ(moved.strategy, grasp.strategy);
  const Grasp back = moved.transformed(transform.inverse());
  EXPECT_TRUE(back.position.isApprox(grasp.position, 1e-5f));
  EXPECT_TRUE(back.frame.isApprox(grasp.frame, 1e-5f));
}

TEST(GripperModel, DefaultsAreValid)
{
  pcl_grasp::GripperModel gripper;
  EXPECT_NO_THROW(gripper.validate());
  EXPECT_FLOAT_EQ(gripper.max_opening, 0.085f);
}

TEST(GripperModel, ValidateNamesTheFieldOutOfRange)
{
  pcl_grasp::GripperModel gripper;
  gripper.finger_depth = 0.f;
  try {
    gripper.validate();
    FAIL() << "no error";
  }
  catch (const pcl_grasp::ParameterError& error) {
    EXPECT_NE(std::string(error.what()).find("finger_depth"), std::string::npos);
  }
  gripper = {};
  gripper.palm_width = 0.05f;  // narrower than the 85 mm opening
  EXPECT_THROW(gripper.validate(), pcl_grasp::ParameterError);
  gripper = {};
  gripper.max_opening = std::numeric_limits<float>::infinity();
  EXPECT_THROW(gripper.validate(), pcl_grasp::ParameterError);
}
