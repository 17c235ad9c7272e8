#include "test_support.h"

#include <array>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

namespace pcl_grasp_test
{
TempDir::TempDir()
{
  static std::atomic<int> counter{0};
  const auto base = std::filesystem::temp_directory_path();
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::random_device rd;
    auto candidate = base / ("pcl_grasp_test_" + std::to_string(::getpid()) + "_" +
                             std::to_string(counter++) + "_" + std::to_string(rd() % 100000));
    if (std::filesystem::create_directory(candidate)) {
      path_ = candidate;
      return;
    }
  }
  throw std::runtime_error("TempDir: could not create a temporary folder");
}

TempDir::~TempDir()
{
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::string
TempDir::file(const std::string& name) const
{
  return (path_ / name).string();
}

void
writeFile(const std::string& path, const std::string& bytes)
{
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out)
    throw std::runtime_error("writeFile: cannot write " + path);
}

std::string
readFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::runtime_error("readFile: cannot read " + path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int
runCommand(const std::string& command, std::string& output)
{
  output.clear();
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe)
    throw std::runtime_error("runCommand: popen failed for " + command);
  std::array<char, 4096> buffer{};
  std::size_t n;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    output.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string
appPath(const std::string& name)
{
  return std::string(PCL_GRASP_BINARY_DIR) + "/bin/" + name;
}

AppRun
runApp(const TempDir& dir, const std::string& app, const std::string& arguments)
{
  AppRun result;
  const std::string err_path = dir.file("stderr.txt");
  result.status =
      runCommand("{ " + appPath(app) + " " + arguments + " 2>'" + err_path + "'; }", result.out);
  result.err = readFile(err_path);
  return result;
}

}  // namespace pcl_grasp_test
