#include "render_test_helpers.h"
#include "test_support.h"

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/grasping/gripper_shape.h>
#include <pcl_grasp/render/object_figure.h>

#include <opencv2/imgcodecs.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>

using pcl_grasp::Canvas;
using pcl_grasp::FigureView;
using pcl_grasp::ObjectFigure;
using pcl_grasp::ObjectFigureData;

namespace
{
/** A bare grasp on a 27-point cube around the origin: approached along -X (from +X) at
 * (0.05, 0, 0.05), closing along Y, 30 mm wide. */
ObjectFigureData
bareGraspData()
{
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
      for (int k = -1; k <= 1; ++k)
        cloud->push_back(pcl::PointXYZ(0.01f * i, 0.01f * j, 0.01f * k));
  ObjectFigureData data;
  data.name = "bare grasp";
  data.cloud = cloud;
  data.has_grasp = true;
  data.grasp.position = {0.05f, 0.f, 0.05f};
  data.grasp.frame = pcl_grasp::Grasp::makeFrame(-Eigen::Vector3f::UnitX(), Eigen::Vector3f::UnitY());
  data.grasp.width = 0.03f;
  return data;
}

pcl_grasp::Colour
pixelAt(const Canvas& canvas, const pcl_grasp::Camera& camera, const Eigen::Vector3f& point)
{
  Eigen::Vector2f pixel;
  float depth;
  EXPECT_TRUE(camera.project(point, pixel, depth));
  return canvas.getPixel(static_cast<int>(std::floor(pixel.x())),
                         static_cast<int>(std::floor(pixel.y())));
}

/** mean |a - b| over all channels, and the share of pixels with a channel differing by more
 * than 32. */
std::pair<double, double>
difference(const cv::Mat& a, const cv::Mat& b)
{
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  const cv::Scalar mean = cv::mean(diff);
  const double mean_abs = (mean[0] + mean[1] + mean[2]) / 3.0;
  std::size_t large = 0;
  for (int y = 0; y < diff.rows; ++y)
    for (int x = 0; x < diff.cols; ++x) {
      const cv::Vec3b& d = diff.at<cv::Vec3b>(y, x);
      large += std::max({d[0], d[1], d[2]}) > 32;
    }
  return {mean_abs, static_cast<double>(large) / static_cast<double>(diff.total())};
}
}  // namespace

TEST(ObjectFigure, FigureHasTheRequestedSize)
{
  ObjectFigure::Parameters parameters;
  parameters.width = 640;
  parameters.height = 480;
  const Canvas canvas = ObjectFigure(parameters).render(pcl_grasp_test::mugFigureData());
  EXPECT_EQ(canvas.getWidth(), 640);
  EXPECT_EQ(canvas.getHeight(), 480);
}

TEST(ObjectFigure, RenderingTwiceGivesIdenticalBytes)
{
  ObjectFigure::Parameters parameters;
  parameters.width = 480;
  parameters.height = 360;
  const ObjectFigure figure(parameters);
  const auto first = figure.render(pcl_grasp_test::mugFigureData()).encodePng();
  const auto second = figure.render(pcl_grasp_test::mugFigureData()).encodePng();
  EXPECT_EQ(first, second);
}

TEST(ObjectFigure, DrawsTheFingersWhereTheGraspIs)
{
  const ObjectFigureData data = bareGraspData();
  const ObjectFigure figure;
  // Top view (right +X, up +Y): the fingers stand apart along Y.
  const Canvas canvas = figure.renderView(data, FigureView::top, 300, 300);
  const pcl_grasp::Camera camera = figure.makeCamera(data, FigureView::top, 300, 300);
  const auto shape = pcl_grasp::GripperShape::fromGrasp(data.grasp, data.gripper);
  // Fingers: x in [0.04, 0.08] (the tips 10 mm beyond the gripping point), pads at y = -+15 mm.
  EXPECT_NEAR(shape.fingers[0].centre.x(), 0.06f, 1e-6f);
  EXPECT_NEAR(shape.fingers[0].centre.y(), -0.02f, 1e-6f);
  EXPECT_NEAR(shape.fingers[1].centre.y(), 0.02f, 1e-6f);
  for (const auto& finger : shape.fingers) {
    EXPECT_TRUE(pcl_grasp_test::looksLikeGripper(pixelAt(canvas, camera, finger.centre)));
    for (const float dx : {-0.015f, 0.015f})
      EXPECT_TRUE(pcl_grasp_test::looksLikeGripper(
          pixelAt(canvas, camera, finger.centre + Eigen::Vector3f(dx, 0.f, 0.f))));
  }
  // Not between the pads, beyond the tips, over the object or outside the fingers.
  EXPECT_FALSE(pcl_grasp_test::looksLikeGripper(pixelAt(canvas, camera, {0.06f, 0.f, 0.05f})));
  EXPECT_FALSE(pcl_grasp_test::looksLikeGripper(pixelAt(canvas, camera, {0.025f, 0.02f, 0.05f})));
  EXPECT_FALSE(pcl_grasp_test::looksLikeGripper(pixelAt(canvas, camera, {0.f, -0.02f, 0.05f})));
  EXPECT_FALSE(pcl_grasp_test::looksLikeGripper(pixelAt(canvas, camera, {0.06f, 0.035f, 0.05f})));
  // The approach arrow ends at the gripping point, which is marked.
  EXPECT_EQ(pixelAt(canvas, camera, data.grasp.position), pcl_grasp::palette::kApproach);
}

TEST(ObjectFigure, DrawsTheCameraDirectionOnTheCamerasSideOnlyWhenKnown)
{
  ObjectFigureData data = bareGraspData();
  data.has_grasp = false;
  const ObjectFigure figure;
  auto count_camera_pixels = [&](const ObjectFigureData& d, int& left, int& right) {
    const Canvas canvas = figure.renderView(d, FigureView::top, 300, 300);
    left = right = 0;
    for (int y = 0; y < 300; ++y)
      for (int x = 0; x < 300; ++x)
        if (canvas.getPixel(x, y) == pcl_grasp::palette::kCamera)
          ++(x < 150 ? left : right);
  };
  int left = 0, right = 0;
  count_camera_pixels(data, left, right);
  EXPECT_EQ(left + right, 0);
  // A camera far out along -X: the arrow lies on the left of the top view (right is +X).
  data.sensor_origin = Eigen::Vector3f(-0.8f, 0.05f, 0.4f);
  count_camera_pixels(data, left, right);
  EXPECT_GT(left, 20);
  EXPECT_EQ(right, 0);
  data.sensor_origin = Eigen::Vector3f(0.8f, 0.05f, 0.4f);
  count_camera_pixels(data, left, right);
  EXPECT_EQ(left, 0);
  EXPECT_GT(right, 20);
}

TEST(ObjectFigure, HandlePointsAreDrawnInTheHandleColour)
{
  ObjectFigureData data = pcl_grasp_test::mugFigureData();
  ASSERT_FALSE(data.handle_indices.empty());
  data.has_grasp = false;
  ObjectFigure::Parameters parameters;
  parameters.far_brightness = 1.f;  // no shading: the exact colour
  const ObjectFigure figure(parameters);
  const Canvas canvas = figure.renderView(data, FigureView::front, 300, 300);
  const pcl_grasp::Camera camera = figure.makeCamera(data, FigureView::front, 300, 300);
  // The handle's outermost points are on no other point's line of sight along Y.
  int handle_coloured = 0;
  for (const auto i : data.handle_indices) {
    const Eigen::Vector3f p = (*data.cloud)[i].getVector3fMap();
    if (p.x() > 0.06f)
      handle_coloured += pixelAt(canvas, camera, p) == pcl_grasp::palette::kHandle;
  }
  EXPECT_GT(handle_coloured, 0);
  // The body's left silhouette shows plain points (grey) only.
  EXPECT_NE(pixelAt(canvas, camera, {-0.04f, 0.f, 0.05f}), pcl_grasp::palette::kHandle);
}

TEST(ObjectFigure, MatchesTheStoredReferenceImage)
{
  // Regenerate after an intended change of the drawing with
  //   PCL_GRASP_UPDATE_REFERENCE_IMAGES=1 ctest -R render.ObjectFigure.MatchesTheStoredReference
  const std::string path =
      std::string(PCL_GRASP_SOURCE_DIR) + "/test/data/render/mug_perspective_160x120.png";
  const Canvas canvas =
      ObjectFigure().renderView(pcl_grasp_test::mugFigureData(), FigureView::perspective, 160, 120);
  if (pcl_grasp_test::updateReferenceImages()) {
    canvas.savePng(path);
    std::cout << "wrote " << path << std::endl;
  }
  const cv::Mat reference = cv::imread(path, cv::IMREAD_COLOR);
  ASSERT_FALSE(reference.empty()) << path << " is missing";
  ASSERT_EQ(reference.cols, 160);
  ASSERT_EQ(reference.rows, 120);
  const auto [mean_abs, large_share] = difference(reference, canvas.getImage());
  EXPECT_LT(mean_abs, 1.0);
  EXPECT_LT(large_share, 0.005);
}

TEST(ObjectFigure, ReferenceComparisonNoticesAMissingGripper)
{
  // The tolerance of MatchesTheStoredReferenceImage is tight enough to see the gripper go.
  const ObjectFigureData data = pcl_grasp_test::mugFigureData();
  ObjectFigure::Parameters parameters;
  const Canvas with = ObjectFigure(parameters).renderView(data, FigureView::perspective, 160, 120);
  parameters.show_gripper = false;
  const Canvas without =
      ObjectFigure(parameters).renderView(data, FigureView::perspective, 160, 120);
  const auto [mean_abs, large_share] = difference(with.getImage(), without.getImage());
  EXPECT_TRUE(mean_abs >= 1.0 || large_share >= 0.005) << mean_abs << " " << large_share;
}

TEST(ObjectFigure, AnnotationMarkersAreDrawnOnTop)
{
  ObjectFigureData data = bareGraspData();
  pcl_grasp::FigureMarker marker;
  marker.position = {0.f, -0.01f, 0.f};
  marker.colour = pcl_grasp::Colour{250, 0, 250};
  marker.radius_px = 4.f;
  data.annotations.markers.push_back(marker);
  const ObjectFigure figure;
  const Canvas canvas = figure.renderView(data, FigureView::front, 200, 200);
  EXPECT_EQ(pixelAt(canvas, figure.makeCamera(data, FigureView::front, 200, 200), marker.position),
            marker.colour);
}

TEST(ObjectFigure, NoCloudIsAnInputError)
{
  ObjectFigureData data;
  data.name = "empty";
  EXPECT_THROW(ObjectFigure().render(data), pcl_grasp::InputError);
  data.cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  EXPECT_THROW(ObjectFigure().render(data), pcl_grasp::InputError);
}

TEST(ObjectFigure, RejectsParametersOutOfRange)
{
  ObjectFigure::Parameters parameters;
  parameters.width = 10;
  EXPECT_THROW(ObjectFigure{parameters}, pcl_grasp::ParameterError);
  parameters = {};
  parameters.fill = 0.f;
  EXPECT_THROW(ObjectFigure{parameters}, pcl_grasp::ParameterError);
  EXPECT_EQ(pcl_grasp::parseFigureView("top"), FigureView::top);
  EXPECT_THROW(pcl_grasp::parseFigureView("under"), pcl_grasp::ParameterError);
}
