// Fuzz target: pcl_grasp_eval's --json output through readEvaluationRecords (what
// pcl_grasp_viewer --confusion reads).
#include "fuzz_support.h"

#include <pcl_grasp/render/evaluation_record.h>

#include <fstream>
#include <string>

namespace
{
constexpr const char* kTarget = "fuzz_evaluation_record";
}

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string path = pcl_grasp::fuzz::scratchFolder() + "/evaluation.json";
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  pcl_grasp::fuzz::acceptsOrRefuses([&] {
    const auto records = pcl_grasp::readEvaluationRecords(path);
    pcl_grasp::fuzz::check(!records.empty(), kTarget, "no experiment, yet no error");
  });
  return 0;
}
