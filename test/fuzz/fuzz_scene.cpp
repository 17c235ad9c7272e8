// Fuzz target: a whole frame through the scene path, ScenePipeline with the shipped
// configuration (models/default/pipeline.yaml and its scene: section), its table and object sizes
// scaled down (300 table points, 30 object points, 2-pixel steps) so that frames of a few thousand
// points reach every stage.
//
// Byte 0, bit 0 picks the input: clear, the rest is a PCD file's bytes read by loadSceneFromBuffer
// (the organized reader: layout, NaN, colour, VIEWPOINT); set, byte 1 is the image's width
// (1-64) and the rest x y z float32 triples filling an organized image row by row (any values:
// NaN, infinities, huge), so that the segmentation sees arbitrary geometry without the reader's
// checks in the way. Bit 1 of byte 0 makes the raw image unorganized (one row).
#include "fuzz_support.h"
#include "pipeline_fuzzing.h"

#include <pcl_grasp/io/scene_loader.h>
#include <pcl_grasp/pipeline/scene_config.h>
#include <pcl_grasp/pipeline/scene_pipeline.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <set>
#include <string_view>

namespace
{
constexpr const char* kTarget = "fuzz_scene";

pcl_grasp::ScenePipeline<pcl::PointXYZRGBA>&
pipeline()
{
  static auto scene = [] {
    pcl_grasp::PipelineConfig config = pcl_grasp::fuzz::shippedConfig();
    auto section = std::make_shared<pcl_grasp::SceneConfig>(
        config.scene ? *config.scene : pcl_grasp::SceneConfig{});
    section->table.min_inliers = 300;
    section->table.pixel_step = 2;
    section->objects.min_cluster_points = 30;
    config.scene = section;
    return std::make_unique<pcl_grasp::ScenePipeline<pcl::PointXYZRGBA>>(config);
  }();
  return *scene;
}

/** What SceneResult promises. */
void
checkSceneResult(const pcl_grasp::SceneResult& result, std::size_t points)
{
  using pcl_grasp::fuzz::check;
  check(result.input_points == points, kTarget, "input_points is not the frame's size");
  check(result.finite_points <= points, kTarget, "more finite points than points");
  if (result.table.found) {
    check(result.table.coefficients.allFinite() &&
              std::abs(result.table.normal().norm() - 1.f) < 1e-3f,
          kTarget, "the table's plane is not finite with a unit normal");
    check(result.table.hull.size() >= 3, kTarget, "a table without a hull");
  }
  else
    check(result.objects.empty(), kTarget, "objects without a table");
  std::set<int> seen;
  for (const auto& object : result.objects) {
    check(!object.segment.indices.empty(), kTarget, "an object without points");
    for (std::size_t k = 0; k < object.segment.indices.size(); ++k) {
      const auto i = object.segment.indices[k];
      check(i >= 0 && static_cast<std::size_t>(i) < points, kTarget, "an index outside the frame");
      check(k == 0 || object.segment.indices[k - 1] < i, kTarget, "indices not ascending");
      check(seen.insert(i).second, kTarget, "a point in two objects");
    }
    check(object.segment.centroid.allFinite(), kTarget, "a centroid that is not finite");
    if (object.classified)
      pcl_grasp::fuzz::checkPipelineResult(
          object.result, object.segment.indices.size(),
          pcl_grasp::fuzz::shippedConfig().grasp_plan.gripper.max_opening, kTarget);
    if (object.has_grasp) {
      check(object.grasp.position.allFinite() && object.grasp.frame.allFinite() &&
                std::isfinite(object.grasp.width),
            kTarget, "a grasp that is not finite");
      check((object.grasp.frame.transpose() * object.grasp.frame - Eigen::Matrix3f::Identity())
                    .cwiseAbs()
                    .maxCoeff() < 1e-3f,
            kTarget, "a grasp frame that is not orthonormal");
    }
  }
}
}  // namespace

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size < 2)
    return 0;
  pcl::PointCloud<pcl::PointXYZRGBA>::Ptr cloud;
  if ((data[0] & 1) == 0) {
    pcl_grasp::fuzz::acceptsOrRefuses([&] {
      cloud = pcl_grasp::io::loadSceneFromBuffer(
          std::string_view(reinterpret_cast<const char*>(data + 1), size - 1),
          pcl_grasp::io::FileFormat::pcd, "fuzz.pcd");
    });
    if (!cloud)
      return 0;
  }
  else {
    const std::size_t width = 1 + data[1] % 64;
    const std::size_t count = (size - 2) / 12;
    const std::size_t height = (data[0] & 2) ? 1 : count / width;
    const std::size_t n = (data[0] & 2) ? count : width * height;
    if (n == 0)
      return 0;
    cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGBA>>();
    cloud->resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      float xyz[3];
      std::memcpy(xyz, data + 2 + 12 * i, sizeof xyz);
      (*cloud)[i].x = xyz[0];
      (*cloud)[i].y = xyz[1];
      (*cloud)[i].z = xyz[2];
    }
    cloud->width = static_cast<std::uint32_t>((data[0] & 2) ? n : width);
    cloud->height = static_cast<std::uint32_t>((data[0] & 2) ? 1 : height);
    cloud->is_dense = false;
  }
  pcl_grasp::fuzz::acceptsOrRefuses([&] {
    const pcl_grasp::SceneResult result = pipeline().run(cloud);
    checkSceneResult(result, cloud->size());
  });
  return 0;
}
