#include "test_support.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

using pcl_grasp_test::appPath;
using pcl_grasp_test::runCommand;
using pcl_grasp_test::TempDir;

TEST(EvalGraspsApp, MissingManifestIsOneErrorLineAndExitCodeOne)
{
  TempDir dir;
  const std::string missing = dir.file("no_such_manifest.tsv");
  std::string output;
  const int status =
      runCommand(appPath("pcl_grasp_eval_grasps") + " --manifest '" + missing + "' -q", output);
  EXPECT_EQ(status, 1) << output;
  std::vector<std::string> lines;
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);)
    if (!line.empty())
      lines.push_back(line);
  ASSERT_EQ(lines.size(), 1u) << output;
  EXPECT_EQ(lines[0].rfind("pcl_grasp_eval_grasps: error: ", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find("no_such_manifest.tsv"), std::string::npos) << lines[0];
}

TEST(EvalGraspsApp, UnknownClassSourceIsAnError)
{
  std::string output;
  const int status = runCommand(appPath("pcl_grasp_eval_grasps") + " --classes oracle -q", output);
  EXPECT_EQ(status, 1) << output;
  EXPECT_NE(output.find("oracle"), std::string::npos) << output;
}
