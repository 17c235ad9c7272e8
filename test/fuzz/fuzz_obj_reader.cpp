// Fuzz target: a OBJ file's bytes through readGeometryFromBuffer and loadObjectFromBuffer.
#include "fuzz_support.h"
#include "geometry_loader_fuzzing.h"

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  pcl_grasp::fuzz::fuzzGeometryLoader(data, size, pcl_grasp::io::FileFormat::obj, "fuzz_obj_reader");
  return 0;
}
