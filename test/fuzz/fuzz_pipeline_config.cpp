// Fuzz target: pipeline.yaml text through parsePipelineConfig; what parses is built into a
// Pipeline (with the shipped bundle when the signature matches) and run on a generated mug.
#include "fuzz_support.h"
#include "pipeline_fuzzing.h"

#include <pcl_grasp/pipeline/pipeline.h>
#include <pcl_grasp/pipeline/pipeline_config.h>

#include <string>

namespace
{
constexpr const char* kTarget = "fuzz_pipeline_config";
}

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  pcl_grasp::PipelineConfig config;
  if (!pcl_grasp::fuzz::acceptsOrRefuses([&] {
        config = pcl_grasp::parsePipelineConfig(text, pcl_grasp::fuzz::scratchFolder(), kTarget);
      }))
    return 0;
  config.model_folder.clear();  // the bundle target fuzzes bundles; this one uses the shipped one
  pcl_grasp::fuzz::acceptsOrRefuses([&] {
    pcl_grasp::Pipeline<pcl::PointXYZ> pipeline(config);
    if (pipeline.getSignature()->configuration() !=
        pcl_grasp::fuzz::shippedSignatureConfiguration())
      return;  // built and checked; the shipped classifier does not fit this signature
    pipeline.setClassifier(pcl_grasp::fuzz::shippedClassifier());
    const auto cloud = pcl_grasp::fuzz::mugCloud();
    pcl_grasp::fuzz::checkPipelineResult(pipeline.run(cloud), cloud->size(),
                                         config.grasp_plan.gripper.max_opening, kTarget);
  });
  return 0;
}
