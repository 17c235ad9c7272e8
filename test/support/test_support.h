#pragma once

#include <filesystem>
#include <string>

namespace pcl_grasp_test
{
/** A fresh folder under the system temp dir, removed with everything in it on destruction. */
class TempDir
{
public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  /** path() / name, as a string. */
  std::string file(const std::string& name) const;

private:
  std::filesystem::path path_;
};

/** Writes bytes to a file verbatim (binary mode). */
void writeFile(const std::string& path, const std::string& bytes);

/** Reads a whole file verbatim. */
std::string readFile(const std::string& path);

/** Runs a shell command, returns its exit status and captures stdout + stderr into output. */
int runCommand(const std::string& command, std::string& output);

/** Path of a built app, e.g. appPath("pcl_grasp_scan"). */
std::string appPath(const std::string& name);

/** What an app run gave: exit status (-1 if killed by a signal), stdout and stderr apart. */
struct AppRun
{
  int status = -1;
  std::string out, err;
};

/** Runs the built app with arguments (shell syntax); stderr goes through dir's stderr.txt. */
AppRun runApp(const TempDir& dir, const std::string& app, const std::string& arguments);

}  // namespace pcl_grasp_test
