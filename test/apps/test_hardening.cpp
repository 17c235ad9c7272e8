// Issue 8 (hardening) in the apps: --max-points and --max-file-mb
// (apps/support/read_limits_options.h), and what scripts/bad_inputs.py found in pcl_grasp_classify.
#include "cloud_fixtures.h"
#include "test_support.h"

#include <pcl_grasp/synthetic/household_objects.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

using pcl_grasp_test::TempDir;
using pcl_grasp_test::writeFile;

namespace
{
using Result = pcl_grasp_test::AppRun;

Result
run(const TempDir& dir, const std::string& app, const std::string& arguments)
{
  return pcl_grasp_test::runApp(dir, app, arguments);
}

/** The lines of text that contain part. */
std::vector<std::string>
linesWith(const std::string& text, const std::string& part)
{
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (line.find(part) != std::string::npos)
      out.push_back(line);
  return out;
}

/** The header of an ascii PCD of n points x y z. */
std::string
asciiPcdHeader(std::size_t n)
{
  return "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " +
         std::to_string(n) + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(n) +
         "\nDATA ascii\n";
}

/** An ascii PCD of n points on a line (x = 0.001 i). */
std::string
asciiPcd(std::size_t n)
{
  std::string text = asciiPcdHeader(n);
  for (std::size_t i = 0; i < n; ++i)
    text += std::to_string(0.001 * static_cast<double>(i)) + " 0 0.05\n";
  return text;
}
}  // namespace

TEST(ReadLimitOptions, MaxPointsRefusesALargerFileWithOneLineNamingFileAndLimit)
{
  TempDir dir;
  const std::string file = dir.file("cloud.pcd");
  writeFile(file, asciiPcd(1001));
  const auto r = run(dir, "pcl_grasp_classify", "-q --max-points 1000 " + file);
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  const auto errors = linesWith(r.err, "error:");
  ASSERT_EQ(errors.size(), 1u) << r.err;
  EXPECT_EQ(errors[0], "pcl_grasp_classify: error: " + file +
                           ": 1001 points is over ReadLimits::max_elements = 1000");
}

TEST(ReadLimitOptions, MaxPointsAtTheFilesCountReadsIt)
{
  TempDir dir;
  const std::string file = dir.file("cloud.pcd");
  writeFile(file, asciiPcd(1001));
  // pcl_grasp_filter only loads and reports: the limit is inclusive.
  const auto r = run(dir, "pcl_grasp_filter", file + " --max-points 1001");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find(file + ": 1001 vertices"), std::string::npos) << r.out;
}

TEST(ReadLimitOptions, MaxFileMbRefusesAFileJustOverOneMebibyte)
{
  TempDir dir;
  const std::string file = dir.file("big.pcd");
  std::string text = asciiPcd(1);
  // Trailing blank lines after the data: still a valid one-point PCD, of 2^20 + 1 bytes.
  text.append((1u << 20) + 1 - text.size(), '\n');
  writeFile(file, text);
  const auto refused = run(dir, "pcl_grasp_classify", "-q --max-file-mb 1 " + file);
  EXPECT_EQ(refused.status, 1) << refused.out << refused.err;
  const auto errors = linesWith(refused.err, "error:");
  ASSERT_EQ(errors.size(), 1u) << refused.err;
  EXPECT_EQ(errors[0], "pcl_grasp_classify: error: " + file +
                           ": file is 1048577 bytes, over ReadLimits::max_file_bytes = 1048576");
  // With 2 MiB the same file gets past the size check (and is then read).
  const auto read = run(dir, "pcl_grasp_filter", file + " --max-file-mb 2");
  EXPECT_EQ(read.status, 0) << read.out << read.err;
}

TEST(ReadLimitOptions, ZeroOrNegativeIsAParameterError)
{
  TempDir dir;
  const auto zero = run(dir, "pcl_grasp_classify", "--max-points 0 x.pcd");
  EXPECT_EQ(zero.status, 1);
  EXPECT_EQ(zero.err, "pcl_grasp_classify: error: --max-points must be >= 1, got 0\n");
  const auto negative = run(dir, "pcl_grasp_filter", "x.pcd --max-file-mb -1");
  EXPECT_EQ(negative.status, 1);
  EXPECT_EQ(negative.err, "pcl_grasp_filter: error: --max-file-mb must be in [1, "
                          "8796093022207], got -1\n");
}

TEST(ReadLimitOptions, EveryAppThatReadsObjectFilesHasThem)
{
  TempDir dir;
  for (const char* app : {"pcl_grasp_classify", "pcl_grasp_features", "pcl_grasp_filter",
                          "pcl_grasp_scan", "pcl_grasp_viewer", "pcl_grasp_dataset_check"}) {
    const auto r = run(dir, app, "--help");
    EXPECT_EQ(r.status, 0) << app << r.err;
    EXPECT_NE(r.out.find("--max-points arg (=10000000)"), std::string::npos) << app << r.out;
    EXPECT_NE(r.out.find("--max-file-mb arg (=2048)"), std::string::npos) << app << r.out;
  }
}

// Found by scripts/bad_inputs.py: the loader drops such points, and classify did not say so.
TEST(ClassifyHardening, DroppedNonFinitePointsAreAWarning)
{
  TempDir dir;
  const auto cloud =
      pcl_grasp_test::sample(pcl_grasp::synthetic::makeObject("bottle", 0), 2000, 1);
  std::string text = asciiPcdHeader(2005);
  for (const auto& p : *cloud)
    text += std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + "\n";
  text += "nan 0 0\ninf 0 0\n0 -inf 0\n0 0 nan\nnan nan nan\n";
  const std::string file = dir.file("five_bad.pcd");
  writeFile(file, text);
  const auto r = run(dir, "pcl_grasp_classify", "-q " + file);
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("\"warnings\":[\"5 points with a NaN or infinite coordinate were dropped\""),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("\"points\":{\"input\":2000,"), std::string::npos) << r.out;
}

// Found by scripts/bad_inputs.py: the message did not name the folder.
TEST(ClassifyHardening, FolderWithoutObjectFilesIsNamed)
{
  TempDir dir;
  const std::string folder = dir.file("folder.ply");
  std::filesystem::create_directories(folder);
  writeFile(dir.file("folder.ply/notes.txt"), "not an object\n");
  const auto r = run(dir, "pcl_grasp_classify", "-q " + folder);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_EQ(r.err, "pcl_grasp_classify: error: " + folder +
                       ": no object files (.pcd .ply .obj .stl .off) found\n");
}
