#include "fuzz_support.h"

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <system_error>

#include <unistd.h>

namespace pcl_grasp
{
namespace fuzz
{
namespace
{
std::string&
folder()
{
  static std::string path;
  return path;
}

void
removeFolder()
{
  std::error_code ec;
  std::filesystem::remove_all(folder(), ec);
}
}  // namespace

Outcomes&
outcomes()
{
  static Outcomes counts;
  return counts;
}

std::string
scratchFolder()
{
  static std::once_flag once;
  std::call_once(once, [] {
    std::string base = "/tmp";
    if (const char* tmp = std::getenv("TMPDIR"))
      base = tmp;
    else if (std::filesystem::is_directory("/dev/shm"))
      base = "/dev/shm";
    std::string pattern = base + "/pcl_grasp_fuzz_XXXXXX";
    if (!mkdtemp(pattern.data())) {
      std::perror("pcl_grasp fuzz: mkdtemp");
      std::abort();
    }
    folder() = pattern;
    std::atexit(removeFolder);
  });
  return folder();
}

std::string
shippedModelFolder()
{
  if (const char* dir = std::getenv("PCL_GRASP_MODEL_DIR"))
    return dir;
  return std::string(PCL_GRASP_SOURCE_DIR) + "/models/default";
}

}  // namespace fuzz
}  // namespace pcl_grasp
