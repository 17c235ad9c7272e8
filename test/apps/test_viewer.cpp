#include "test_support.h"

#include <opencv2/imgcodecs.hpp>

#include <gtest/gtest.h>

#include <sstream>
#include <string>

using pcl_grasp_test::readFile;
using pcl_grasp_test::TempDir;
using pcl_grasp_test::writeFile;

namespace
{
using Result = pcl_grasp_test::AppRun;

const std::string kMug = std::string(PCL_GRASP_SOURCE_DIR) + "/test/data/mug.ply";

Result
viewer(const TempDir& dir, const std::string& arguments)
{
  return pcl_grasp_test::runApp(dir, "pcl_grasp_viewer", "--points 1500 " + arguments);
}

std::size_t
lineCount(const std::string& text)
{
  std::size_t n = 0;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    n += !line.empty();
  return n;
}
}  // namespace

TEST(ViewerApp, WritesAFigureOfTheMug)
{
  TempDir dir;
  const auto r = viewer(dir, kMug + " -o " + dir.file("mug.png") + " --width 600 --height 450");
  ASSERT_EQ(r.status, 0) << r.err;
  const cv::Mat image = cv::imread(dir.file("mug.png"), cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 600);
  EXPECT_EQ(image.rows, 450);
  EXPECT_NE(r.err.find(": mug; wrote"), std::string::npos) << r.err;
}

TEST(ViewerApp, ResultLineReplacesTheShownClassAndChecksTheGrasp)
{
  TempDir dir;
  // The class comes from the line; the grasp is checked against the mug's own mesh.
  const std::string line =
      "{\"file\":\"mug.ply\",\"class\":\"plate\",\"rejected\":false,\"margins\":{\"plate\":1},"
      "\"grasp\":{\"position\":[0.07,0,0.05],\"approach\":[-1,0,0],\"closing\":[0,1,0],"
      "\"width\":0.012,\"score\":1,\"strategy\":\"mug_handle\",\"feasible\":true},"
      "\"timings_ms\":{\"total\":1},\"warnings\":[]}";
  writeFile(dir.file("result.jsonl"), line + "\n");
  const auto r = viewer(dir, kMug + " --result " + dir.file("result.jsonl") + " --check -o " +
                                 dir.file("out.png") + " --width 400 --height 300");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find(": plate; wrote"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("check against " + kMug + ": "), std::string::npos) << r.err;
  EXPECT_FALSE(cv::imread(dir.file("out.png")).empty());
}

TEST(ViewerApp, MissingFileIsOneErrorLine)
{
  TempDir dir;
  const auto r = viewer(dir, dir.file("missing.ply") + " -o " + dir.file("out.png"));
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(lineCount(r.err), 1u) << r.err;
  EXPECT_EQ(r.err.rfind("pcl_grasp_viewer: error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("missing.ply"), std::string::npos) << r.err;
}

TEST(ViewerApp, BadResultJsonIsOneErrorLine)
{
  TempDir dir;
  writeFile(dir.file("bad.jsonl"), "{\"class\": mug\n");
  const auto r = viewer(dir, kMug + " --result " + dir.file("bad.jsonl") + " -o " +
                                 dir.file("out.png"));
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(lineCount(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("pcl_grasp_viewer: error: " + dir.file("bad.jsonl")), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("malformed JSON"), std::string::npos) << r.err;
}

TEST(ViewerApp, UnwritableOutputIsOneErrorLine)
{
  TempDir dir;
  const auto r = viewer(dir, kMug + " -o " + dir.file("no/such/folder/out.png"));
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(lineCount(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("pcl_grasp_viewer: error: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cannot write"), std::string::npos) << r.err;
}

TEST(ViewerApp, ConfusionMatrixOfTheSelectedExperiment)
{
  TempDir dir;
  writeFile(dir.file("eval.jsonl"),
            "{\"signature\":\"ours\",\"kernel\":\"linear\",\"accuracy\":1,\"confusion\":"
            "{\"mug->mug\":3}}\n"
            "{\"signature\":\"ours\",\"kernel\":\"rbf\",\"accuracy\":0.5,\"confusion\":"
            "{\"mug->mug\":1,\"mug->plate\":1}}\n");
  const auto ok = viewer(dir, "--confusion " + dir.file("eval.jsonl") +
                                  " --select kernel=rbf -o " + dir.file("c.png") +
                                  " --width 300 --height 200");
  ASSERT_EQ(ok.status, 0) << ok.err;
  const cv::Mat image = cv::imread(dir.file("c.png"));
  EXPECT_EQ(image.cols, 300);
  EXPECT_EQ(image.rows, 200);
  EXPECT_NE(ok.err.find("ours rbf"), std::string::npos) << ok.err;

  const auto none = viewer(dir, "--confusion " + dir.file("eval.jsonl") +
                                    " --select kernel=quadratic -o " + dir.file("d.png"));
  EXPECT_EQ(none.status, 1);
  EXPECT_EQ(lineCount(none.err), 1u) << none.err;
  EXPECT_NE(none.err.find("no experiment matches"), std::string::npos) << none.err;
}

TEST(ViewerApp, SheetWithManifestLabels)
{
  TempDir dir;
  writeFile(dir.file("mug.ply"), readFile(kMug));
  writeFile(dir.file("manifest.tsv"), "path\tlabel\tR\tscale_to_m\n"
                                      "mug.ply\tbottle\t1,0,0,0,1,0,0,0,1\t1\n");
  const auto r = viewer(dir, "--sheet --manifest " + dir.file("manifest.tsv") + " -o " +
                                 dir.file("sheet.png") + " --width 160 --height 150");
  ASSERT_EQ(r.status, 0) << r.err;
  const cv::Mat image = cv::imread(dir.file("sheet.png"));
  EXPECT_EQ(image.cols, 160);
  EXPECT_EQ(image.rows, 150);
  // The mug the manifest calls a bottle is marked.
  EXPECT_NE(r.err.find("1 objects, 0 failed, 1 misclassified"), std::string::npos) << r.err;
}

TEST(ViewerApp, HelpExitsZero)
{
  TempDir dir;
  const auto r = viewer(dir, "--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("--confusion"), std::string::npos);
  EXPECT_NE(r.out.find("--result"), std::string::npos);
}
