// Fuzz target: a dataset manifest (manifest.tsv) through readManifest.
#include "fuzz_support.h"

#include <pcl_grasp/io/dataset_manifest.h>

#include <Eigen/LU>

#include <cmath>
#include <fstream>
#include <string>

namespace
{
constexpr const char* kTarget = "fuzz_dataset_manifest";
}

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string path = pcl_grasp::fuzz::scratchFolder() + "/manifest.tsv";
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  pcl_grasp::fuzz::acceptsOrRefuses([&] {
    for (const auto& entry : pcl_grasp::readManifest(path)) {
      pcl_grasp::fuzz::check(!entry.path.empty() && !entry.label.empty(), kTarget,
                             "an entry without a path or label");
      pcl_grasp::fuzz::check(entry.scale_to_m > 0.0 && std::isfinite(entry.scale_to_m), kTarget,
                             "an entry with a scale that is not positive and finite");
      pcl_grasp::fuzz::check(entry.rotation.allFinite() &&
                                 std::abs(entry.rotation.determinant() - 1.f) < 1e-2f,
                             kTarget, "an entry whose rotation is not proper");
    }
  });
  return 0;
}
