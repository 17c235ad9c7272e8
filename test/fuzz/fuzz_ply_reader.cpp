// Fuzz target: a PLY file's bytes through readGeometryFromBuffer and loadObjectFromBuffer.
#include "fuzz_support.h"
#include "geometry_loader_fuzzing.h"

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  pcl_grasp::fuzz::fuzzGeometryLoader(data, size, pcl_grasp::io::FileFormat::ply, "fuzz_ply_reader");
  return 0;
}
