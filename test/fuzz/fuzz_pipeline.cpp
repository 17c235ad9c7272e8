// Fuzz target: the whole pipeline (shipped bundle) on a cloud decoded from bytes.
//
// Byte 0 picks the configuration: even, the shipped models/default/pipeline.yaml (voxel grid,
// outlier removal, alignment, signature, SVM, grasp); odd, the same without any filter, so that
// the raw points (duplicates, collinear or coplanar sets, a handful of points) reach the alignment,
// the signature and the grasp estimators as they are. Byte 1, bit 0: set a sensor origin (the
// next 12 bytes). The rest is x y z float32 triples, any values: NaN, infinities, denormals, huge.
#include "fuzz_support.h"
#include "pipeline_fuzzing.h"

#include <pcl_grasp/pipeline/pipeline.h>

#include <cstring>
#include <memory>

namespace
{
constexpr const char* kTarget = "fuzz_pipeline";

float
readFloat(const std::uint8_t* bytes)
{
  float value;
  std::memcpy(&value, bytes, sizeof value);
  return value;
}

pcl_grasp::Pipeline<pcl::PointXYZ>&
pipeline(bool with_filters)
{
  static auto make = [](bool filters) {
    pcl_grasp::PipelineConfig config = pcl_grasp::fuzz::shippedConfig();
    if (!filters)
      config.filters.clear();
    return std::make_unique<pcl_grasp::Pipeline<pcl::PointXYZ>>(config);
  };
  static auto filtered = make(true);
  static auto raw = make(false);
  return with_filters ? *filtered : *raw;
}
}  // namespace

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size < 2)
    return 0;
  const bool with_filters = (data[0] & 1) == 0;
  const bool with_origin = (data[1] & 1) != 0;
  std::size_t offset = 2;
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  if (with_origin && size >= offset + 12) {
    cloud->sensor_origin_ = Eigen::Vector4f(readFloat(data + offset), readFloat(data + offset + 4),
                                            readFloat(data + offset + 8), 0.f);
    offset += 12;
  }
  for (; offset + 12 <= size; offset += 12)
    cloud->push_back(pcl::PointXYZ(readFloat(data + offset), readFloat(data + offset + 4),
                                   readFloat(data + offset + 8)));
  cloud->is_dense = false;

  auto& chosen = pipeline(with_filters);
  pcl_grasp::fuzz::acceptsOrRefuses([&] {
    const pcl_grasp::PipelineResult result = chosen.run(cloud);
    pcl_grasp::fuzz::checkPipelineResult(
        result, cloud->size(), pcl_grasp::fuzz::shippedConfig().grasp_plan.gripper.max_opening,
        kTarget);
  });
  return 0;
}
