#include <pcl_grasp/render/camera.h>
#include <pcl_grasp/render/canvas.h>
#include <pcl_grasp/render/scene_painter.h>

#include <gtest/gtest.h>

#include <cmath>

using pcl_grasp::Camera;
using pcl_grasp::Canvas;
using pcl_grasp::Colour;
using pcl_grasp::ScenePainter;

namespace
{
const Colour kBlack{0, 0, 0};
const Colour kGrey{200, 200, 200};

/** Front view, 1 mm per pixel, 100 x 100, centred on the origin. */
Camera
frontCamera()
{
  return Camera::orthographic({0.f, -1.f, 0.f}, Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitZ(),
                              100, 100, 0.001f);
}
}  // namespace

TEST(ScenePainter, NearerPointsAreBrighter)
{
  Canvas canvas(100, 100, kBlack);
  ScenePainter painter(canvas, frontCamera());
  painter.setDepthShading(0.9f, 1.1f, 0.5f);
  painter.drawPoint({-0.02f, -0.1f, 0.f}, kGrey, 1.f);  // depth 0.9: full brightness
  painter.drawPoint({0.02f, 0.1f, 0.f}, kGrey, 1.f);    // depth 1.1: half
  EXPECT_EQ(canvas.getPixel(30, 50), kGrey);
  EXPECT_EQ(canvas.getPixel(70, 50), (Colour{100, 100, 100}));
  EXPECT_EQ(painter.shade(kGrey, 1.0f), (Colour{150, 150, 150}));
}

TEST(ScenePainter, NearerPointWinsAtTheSamePixel)
{
  Canvas canvas(100, 100, kBlack);
  ScenePainter painter(canvas, frontCamera());
  painter.drawPoint({0.f, 0.05f, 0.f}, Colour{255, 0, 0}, 2.f);
  painter.drawPoint({0.f, -0.05f, 0.f}, Colour{0, 255, 0}, 2.f);
  painter.drawPoint({0.f, 0.10f, 0.f}, Colour{0, 0, 255}, 2.f);
  EXPECT_EQ(canvas.getPixel(50, 50), (Colour{0, 255, 0}));
  EXPECT_NEAR(canvas.getDepth(50, 50), 0.95f, 1e-6f);
}

TEST(ScenePainter, SolidBoxCoversItsProjection)
{
  Canvas canvas(100, 100, kBlack);
  ScenePainter painter(canvas, frontCamera());
  pcl_grasp::OrientedBox box;
  box.centre = {0.01f, 0.f, 0.02f};
  box.half_extents = {0.005f, 0.005f, 0.01f};
  painter.drawBox(box, Colour{0, 0, 250});
  // x in [5, 15] mm -> columns 55..64, z in [10, 30] mm -> rows 20..39; the face towards the
  // camera is lit fully.
  EXPECT_EQ(canvas.getPixel(60, 30), (Colour{0, 0, 250}));
  EXPECT_EQ(canvas.getPixel(55, 20), (Colour{0, 0, 250}));
  EXPECT_EQ(canvas.getPixel(64, 39), (Colour{0, 0, 250}));
  EXPECT_EQ(canvas.getPixel(66, 30), kBlack);
  EXPECT_EQ(canvas.getPixel(60, 41), kBlack);
  EXPECT_NEAR(canvas.getDepth(60, 30), 0.995f, 1e-5f);
}

TEST(ScenePainter, LineCrossingThePerspectiveNearPlaneIsClipped)
{
  Canvas canvas(64, 64, kBlack);
  const Camera camera = Camera::perspective({0.f, -1.f, 0.f}, Eigen::Vector3f::Zero(),
                                            Eigen::Vector3f::UnitZ(), 64, 64, 1.f);
  ScenePainter painter(canvas, camera);
  // From behind the eye to the target: only the visible part is drawn, ending at the centre.
  painter.drawLine({0.f, -3.f, 0.5f}, Eigen::Vector3f::Zero(), Colour{255, 255, 255});
  EXPECT_EQ(canvas.getPixel(32, 32), (Colour{255, 255, 255}));
}

TEST(ScenePainter, MarkerIsDrawnOverNearerGeometry)
{
  Canvas canvas(100, 100, kBlack);
  ScenePainter painter(canvas, frontCamera());
  painter.drawPoint({0.f, -0.5f, 0.f}, kGrey, 6.f, false);
  painter.drawMarker({0.f, 0.5f, 0.f}, Colour{0, 255, 0}, 3.f);
  EXPECT_EQ(canvas.getPixel(50, 50), (Colour{0, 255, 0}));
  // The outline ring, one pixel beyond the radius.
  EXPECT_EQ(canvas.getPixel(53, 50), kBlack);
  EXPECT_EQ(canvas.getPixel(55, 50), kGrey);
}
