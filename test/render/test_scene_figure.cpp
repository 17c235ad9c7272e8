#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/render/scene_figure.h>
#include <pcl_grasp/segmentation/table_frame.h>
#include <pcl_grasp/segmentation/table_plane_segmentation.h>
#include <pcl_grasp/segmentation/tabletop_object_extraction.h>
#include <pcl_grasp/synthetic/household_objects.h>

#include "synthetic_scene.h"

#include <gtest/gtest.h>

namespace
{
using pcl_grasp::SceneFigure;
using pcl_grasp_test::makeSyntheticScene;

/** A frame's result as ScenePipeline would give it, without the classifier: table, objects (all
 * "bottle"), no grasps but the first object's. */
pcl_grasp::SceneFigureData
sceneData()
{
  static const auto scene = makeSyntheticScene(
      {{pcl_grasp::synthetic::makeObject("bottle"), {-0.15f, 0.f}},
       {pcl_grasp::synthetic::makeObject("bowl"), {0.15f, 0.f}}});
  pcl_grasp::SceneFigureData data;
  data.name = "synthetic";
  data.cloud = scene.cloud;
  pcl_grasp::TablePlaneSegmentation<pcl::PointXYZRGBA> table;
  table.setInputCloud(scene.cloud);
  table.segment(data.result.table);
  pcl_grasp::TabletopObjectExtraction<pcl::PointXYZRGBA> extraction;
  extraction.setInputCloud(scene.cloud);
  extraction.setTable(data.result.table);
  std::vector<pcl_grasp::TabletopObject> objects;
  extraction.segment(objects);
  for (std::size_t k = 0; k < objects.size(); ++k) {
    pcl_grasp::SceneObjectResult object;
    object.id = static_cast<int>(k);
    object.segment = objects[k];
    object.frame = pcl_grasp::TableFrame::at(data.result.table.coefficients, objects[k].centroid,
                                             Eigen::Vector3f::Zero());
    object.classified = true;
    object.result.label = "bottle";
    data.result.objects.push_back(object);
  }
  auto& first = data.result.objects.front();
  first.has_grasp = true;
  first.grasp.position = first.segment.centroid;
  first.grasp.frame = pcl_grasp::Grasp::makeFrame(
      first.frame.to_cloud.linear().col(0), first.frame.to_cloud.linear().col(1));
  first.grasp.width = 0.06f;
  first.grasp.strategy = "bottle_side";
  return data;
}

TEST(SceneFigure, FrameViewIsTheFramePixelForPixel)
{
  const auto data = sceneData();
  SceneFigure::Parameters parameters;
  parameters.panel_width = 320;
  parameters.panel_height = 240;
  const SceneFigure figure(parameters);
  const pcl_grasp::Camera camera = figure.frameCamera(data);
  // The fitted pinhole puts each point in its own pixel.
  int checked = 0;
  for (std::size_t i = 0; i < data.cloud->size(); i += 97) {
    const auto& p = (*data.cloud)[i];
    if (!p.getVector3fMap().allFinite())
      continue;
    Eigen::Vector2f pixel;
    float depth;
    ASSERT_TRUE(camera.project(p.getVector3fMap(), pixel, depth));
    EXPECT_NEAR(pixel.x(), float(i % 320) + 0.5f, 0.05f);
    EXPECT_NEAR(pixel.y(), float(i / 320) + 0.5f, 0.05f);
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST(SceneFigure, ObjectsAreOutlinedInTheirColours)
{
  const auto data = sceneData();
  ASSERT_EQ(data.result.objects.size(), 2u);
  SceneFigure::Parameters parameters;
  parameters.panel_width = 320;
  parameters.panel_height = 240;
  const pcl_grasp::Canvas canvas = SceneFigure(parameters).render(data);
  EXPECT_EQ(canvas.getWidth(), 640);
  EXPECT_GT(canvas.getHeight(), 240);
  for (const auto& object : data.result.objects) {
    const pcl_grasp::Colour colour = SceneFigure::objectColour(object.id);
    std::size_t outlined = 0;
    for (const auto i : object.segment.indices)
      outlined += canvas.getPixel(static_cast<int>(i % 320), static_cast<int>(i / 320)) == colour;
    EXPECT_GT(outlined, 20u) << "object " << object.id;
  }
  // A pixel of the table away from everything keeps the frame's colour (grey).
  const auto& table = data.result.table;
  const int i = table.inliers[table.inliers.size() / 2];
  EXPECT_EQ(canvas.getPixel(i % 320, i / 320), pcl_grasp::Colour(0x80, 0x80, 0x80));
}

TEST(SceneFigure, NoTableIsSaid)
{
  pcl_grasp::SceneFigureData data;
  data.cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGBA>>(40, 30);
  data.result.table.problem = "nothing";
  const pcl_grasp::Canvas canvas = SceneFigure().render(data);
  EXPECT_EQ(canvas.getWidth(), 1280);
  EXPECT_THROW(SceneFigure().render(pcl_grasp::SceneFigureData{}), pcl_grasp::InputError);
  SceneFigure::Parameters bad;
  bad.panel_width = 10;
  EXPECT_THROW(SceneFigure{bad}, pcl_grasp::ParameterError);
}

}  // namespace
