#pragma once

#include <pcl_grasp/core/errors.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace pcl_grasp_apps
{
/** A fresh folder under the system's temporary directory, removed with everything in it when
 * this goes out of scope. */
class TemporaryFolder
{
public:
  /** Throws InputError if it cannot be made. */
  explicit TemporaryFolder(const std::string& prefix)
  {
    std::string pattern =
        (std::filesystem::temp_directory_path() / (prefix + "_XXXXXX")).string();
    std::vector<char> buffer(pattern.begin(), pattern.end());
    buffer.push_back('\0');
    if (!mkdtemp(buffer.data()))
      throw pcl_grasp::InputError(pattern + ": cannot make a temporary folder: " +
                                  std::strerror(errno));
    path_ = buffer.data();
  }
  ~TemporaryFolder()
  {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder&
  operator=(const TemporaryFolder&) = delete;

  const std::string&
  path() const
  {
    return path_;
  }

private:
  std::string path_;
};

}  // namespace pcl_grasp_apps
