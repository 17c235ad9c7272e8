#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/render/camera.h>

#include <gtest/gtest.h>

#include <cmath>

using pcl_grasp::Camera;

TEST(Camera, OrthographicPointLandsOnTheKnownPixel)
{
  // Looking along +Y at the origin: right +X, up +Z, 1 cm per pixel, centre (50, 40).
  const Camera camera = Camera::orthographic({0.f, -1.f, 0.f}, Eigen::Vector3f::Zero(),
                                             Eigen::Vector3f::UnitZ(), 100, 80, 0.01f);
  Eigen::Vector2f pixel;
  float depth = 0.f;
  ASSERT_TRUE(camera.project({0.105f, 0.25f, 0.205f}, pixel, depth));
  EXPECT_NEAR(pixel.x(), 50.f + 10.5f, 1e-4f);
  EXPECT_NEAR(pixel.y(), 40.f - 20.5f, 1e-4f);
  EXPECT_EQ(static_cast<int>(std::floor(pixel.x())), 60);
  EXPECT_EQ(static_cast<int>(std::floor(pixel.y())), 19);
  EXPECT_NEAR(depth, 1.25f, 1e-6f);
  EXPECT_TRUE(camera.getRight().isApprox(Eigen::Vector3f::UnitX()));
  EXPECT_TRUE(camera.getUp().isApprox(Eigen::Vector3f::UnitZ()));
}

TEST(Camera, PerspectivePointLandsOnTheKnownPixel)
{
  // 90 degrees vertical field of view over 100 rows: f = 50 px.
  const Camera camera = Camera::perspective({0.f, -1.f, 0.f}, Eigen::Vector3f::Zero(),
                                            Eigen::Vector3f::UnitZ(), 120, 100,
                                            static_cast<float>(M_PI) / 2.f);
  EXPECT_NEAR(camera.getFocalLengthPixels(), 50.f, 1e-4f);
  Eigen::Vector2f pixel;
  float depth = 0.f;
  // At depth 2 a point 0.2 m right and 0.4 m up is 5 px right and 10 px up of the centre.
  ASSERT_TRUE(camera.project({0.2f, 1.f, 0.4f}, pixel, depth));
  EXPECT_NEAR(depth, 2.f, 1e-6f);
  EXPECT_NEAR(pixel.x(), 60.f + 5.f, 1e-4f);
  EXPECT_NEAR(pixel.y(), 50.f - 10.f, 1e-4f);
  EXPECT_NEAR(camera.metresPerPixelAt(2.f), 0.04f, 1e-6f);
}

TEST(Camera, PerspectiveHidesPointsBehindTheEye)
{
  const Camera camera = Camera::perspective({0.f, -1.f, 0.f}, Eigen::Vector3f::Zero(),
                                            Eigen::Vector3f::UnitZ(), 64, 64, 1.f);
  Eigen::Vector2f pixel;
  float depth;
  EXPECT_FALSE(camera.project({0.f, -2.f, 0.f}, pixel, depth));
  EXPECT_FALSE(camera.project({0.f, -1.f, 0.f}, pixel, depth));
  EXPECT_TRUE(camera.project({0.f, 0.f, 0.f}, pixel, depth));
}

TEST(Camera, TopViewHasXRightAndYUp)
{
  const Camera camera = Camera::orthographic({0.f, 0.f, 1.f}, Eigen::Vector3f::Zero(),
                                             Eigen::Vector3f::UnitY(), 10, 10, 0.1f);
  Eigen::Vector2f pixel;
  float depth;
  ASSERT_TRUE(camera.project({0.2f, 0.3f, 0.f}, pixel, depth));
  EXPECT_NEAR(pixel.x(), 7.f, 1e-4f);
  EXPECT_NEAR(pixel.y(), 2.f, 1e-4f);
}

TEST(Camera, RejectsDegenerateLookAt)
{
  EXPECT_THROW(Camera::orthographic(Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero(),
                                    Eigen::Vector3f::UnitZ(), 10, 10, 0.1f),
               pcl_grasp::ParameterError);
  EXPECT_THROW(Camera::orthographic({0.f, 0.f, 1.f}, Eigen::Vector3f::Zero(),
                                    Eigen::Vector3f::UnitZ(), 10, 10, 0.1f),
               pcl_grasp::ParameterError);
  EXPECT_THROW(Camera::orthographic({0.f, -1.f, 0.f}, Eigen::Vector3f::Zero(),
                                    Eigen::Vector3f::UnitZ(), 0, 10, 0.1f),
               pcl_grasp::ParameterError);
  EXPECT_THROW(Camera::perspective({0.f, -1.f, 0.f}, Eigen::Vector3f::Zero(),
                                   Eigen::Vector3f::UnitZ(), 10, 10, 4.f),
               pcl_grasp::ParameterError);
}
