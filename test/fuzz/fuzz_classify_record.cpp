// Fuzz target: a line of pcl_grasp_classify's JSON output through ClassifyRecord::parse and
// applyTo (what pcl_grasp_viewer --result reads).
#include "fuzz_support.h"

#include <pcl_grasp/pipeline/classify_record.h>

#include <string>

namespace
{
constexpr const char* kTarget = "fuzz_classify_record";
}

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string line(reinterpret_cast<const char*>(data), size);
  pcl_grasp::fuzz::acceptsOrRefuses([&] {
    const auto record = pcl_grasp::ClassifyRecord::parse(line, kTarget);
    pcl_grasp::fuzz::check(record.classes.size() == record.margins.size(), kTarget,
                           "not one margin per class");
    pcl_grasp::fuzz::check(!record.sensor_origin || pcl_grasp::fuzz::isFinite(*record.sensor_origin),
                           kTarget, "a non-finite sensor origin accepted");
    pcl_grasp::PipelineResult result;
    record.applyTo(result);
    if (result.has_grasp) {
      pcl_grasp::fuzz::check(result.grasp.frame.allFinite() &&
                                 pcl_grasp::fuzz::isFinite(result.grasp.position),
                             kTarget, "a non-finite grasp accepted");
    }
  });
  return 0;
}
