#pragma once
// Shared by the render tests: a generated mug as figure data, and colour checks.

#include "cloud_fixtures.h"

#include <pcl_grasp/grasping/mug_handle_grasp.h>
#include <pcl_grasp/render/canvas.h>
#include <pcl_grasp/render/colour.h>
#include <pcl_grasp/render/object_figure_data.h>
#include <pcl_grasp/synthetic/household_objects.h>

#include <opencv2/core.hpp>

#include <cstdlib>
#include <string>

namespace pcl_grasp_test
{
/** The default mug (48 segments) sampled with 3000 points: it stands on z = 0 with its handle
 * along +X, as the aligned frame has it. Roles computed, grasp from MugHandleGrasp. */
inline pcl_grasp::ObjectFigureData
mugFigureData()
{
  pcl_grasp::synthetic::MugParameters mug;
  mug.segments = 48;
  pcl_grasp::ObjectFigureData data;
  data.name = "generated mug";
  data.cloud = sample(pcl_grasp::synthetic::makeMug(mug), 3000, 7);
  data.label = "mug";
  data.classes = {"bottle", "plate", "mug"};
  data.margins = {-1.0, -1.2, 0.8};
  pcl_grasp::MugHandleGrasp estimator;
  data.grasp = estimator.estimate({data.cloud, "mug", data.gripper, std::nullopt});
  data.has_grasp = true;
  data.timings_ms = {{"alignment", 0.5}, {"total", 1.5}};
  data.computeRoles();
  return data;
}

/** The gripper's blue, at any brightness the shading gives it. */
inline bool
looksLikeGripper(const pcl_grasp::Colour& c)
{
  return c.b > 60 && c.b > 1.8f * c.r && c.b > 1.5f * c.g;
}

/** Pixel values as one row-major sequence of BGR bytes, for exact comparisons. */
inline std::string
pixelBytes(const pcl_grasp::Canvas& canvas)
{
  const cv::Mat& image = canvas.getImage();
  std::string bytes;
  for (int y = 0; y < image.rows; ++y)
    bytes.append(reinterpret_cast<const char*>(image.ptr(y)), image.cols * 3);
  return bytes;
}

/** True when the environment asks the tests to rewrite their reference images. */
inline bool
updateReferenceImages()
{
  const char* value = std::getenv("PCL_GRASP_UPDATE_REFERENCE_IMAGES");
  return value && std::string(value) == "1";
}

}  // namespace pcl_grasp_test
