#include "../pipeline/pipeline_test_helpers.h"
#include "test_support.h"

#include <pcl_grasp/io/ply_writer.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

using pcl_grasp_test::TempDir;
using pcl_grasp_test::writeFile;

namespace
{
using Result = pcl_grasp_test::AppRun;

/** A folder with the small bundle, its pipeline.yaml, and objects/{bottle,mug}.ply. */
struct Fixture
{
  TempDir dir;
  Fixture()
  {
    pcl_grasp_test::saveSmallBundle(dir.file("model"));
    writeFile(dir.file("pipeline.yaml"), pcl_grasp_test::standardConfigText());
    std::filesystem::create_directories(dir.path() / "objects");
    pcl_grasp::io::writePlyMesh(dir.file("objects/bottle.ply"), pcl_grasp_test::bottleMesh());
    pcl_grasp::io::writePlyMesh(dir.file("objects/mug.ply"), pcl_grasp_test::mugMesh());
  }

  Result
  classify(const std::string& arguments) const
  {
    return pcl_grasp_test::runApp(dir, "pcl_grasp_classify", "--points 2000 " + arguments);
  }
};

std::vector<std::string>
lines(const std::string& text)
{
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty())
      out.push_back(line);
  return out;
}

boost::property_tree::ptree
parseJson(const std::string& line)
{
  boost::property_tree::ptree tree;
  std::istringstream in(line);
  boost::property_tree::read_json(in, tree);
  return tree;
}
}  // namespace

TEST(ClassifyApp, PrintsOneJsonObjectPerFile)
{
  Fixture f;
  const auto r = f.classify("--config " + f.dir.file("pipeline.yaml") + " " +
                            f.dir.file("objects/bottle.ply") + " " + f.dir.file("objects/mug.ply"));
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const auto out = lines(r.out);
  ASSERT_EQ(out.size(), 2u) << r.out;
  const char* expected[] = {"bottle", "mug"};
  for (std::size_t i = 0; i < 2; ++i) {
    const auto json = parseJson(out[i]);
    EXPECT_EQ(json.get<std::string>("file"),
              f.dir.file(std::string("objects/") + expected[i] + ".ply"));
    EXPECT_EQ(json.get<std::string>("class"), expected[i]);
    for (const char* c : {"bottle", "plate", "mug"})
      EXPECT_NO_THROW(json.get<double>(std::string("margins.") + c)) << out[i];
    EXPECT_EQ(json.get_child("grasp.position").size(), 3u) << out[i];
    EXPECT_EQ(json.get_child("grasp.approach").size(), 3u) << out[i];
    EXPECT_EQ(json.get_child("grasp.closing").size(), 3u) << out[i];
    EXPECT_GT(json.get<double>("grasp.width"), 0.0) << out[i];
    EXPECT_FALSE(json.get<std::string>("grasp.strategy").empty()) << out[i];
    for (const char* stage : {"voxel_grid", "outlier_removal", "alignment", "signature",
                              "classifier", "grasp", "total"})
      EXPECT_GE(json.get<double>(std::string("timings_ms.") + stage), 0.0) << out[i];
    EXPECT_NO_THROW(json.get_child("warnings")) << out[i];
  }
  EXPECT_NE(r.err.find("2 files, 2 ok, 0 failed; bottle 1, mug 1"), std::string::npos) << r.err;
}

TEST(ClassifyApp, BadFileGivesAnErrorObjectAndTheOthersArePrinted)
{
  Fixture f;
  writeFile(f.dir.file("broken.ply"), "ply\nformat nonsense\n");
  const auto r = f.classify("--config " + f.dir.file("pipeline.yaml") + " " +
                            f.dir.file("broken.ply") + " " + f.dir.file("objects/mug.ply"));
  EXPECT_EQ(r.status, 1);
  const auto out = lines(r.out);
  ASSERT_EQ(out.size(), 2u) << r.out;
  const auto bad = parseJson(out[0]);
  EXPECT_EQ(bad.get<std::string>("file"), f.dir.file("broken.ply"));
  EXPECT_FALSE(bad.get<std::string>("error").empty());
  EXPECT_EQ(bad.count("class"), 0u);
  EXPECT_EQ(parseJson(out[1]).get<std::string>("class"), "mug");
  EXPECT_NE(r.err.find("error: " + f.dir.file("broken.ply")), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("2 files, 1 ok, 1 failed"), std::string::npos) << r.err;
}

TEST(ClassifyApp, FolderInputAndModelOverride)
{
  Fixture f;
  writeFile(f.dir.file("nomodel.yaml"), "signature: ours\n");
  const auto r = f.classify("--config " + f.dir.file("nomodel.yaml") + " --model " +
                            f.dir.file("model") + " " + f.dir.file("objects"));
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const auto out = lines(r.out);
  ASSERT_EQ(out.size(), 2u) << r.out;
  EXPECT_EQ(parseJson(out[0]).get<std::string>("class"), "bottle");
  EXPECT_EQ(parseJson(out[1]).get<std::string>("class"), "mug");
}

TEST(ClassifyApp, GlobInput)
{
  Fixture f;
  const auto r = f.classify("--config " + f.dir.file("pipeline.yaml") + " '" +
                            f.dir.file("objects/m*.ply") + "'");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const auto out = lines(r.out);
  ASSERT_EQ(out.size(), 1u) << r.out;
  EXPECT_EQ(parseJson(out[0]).get<std::string>("class"), "mug");
}

TEST(ClassifyApp, TableFormat)
{
  Fixture f;
  const auto r = f.classify("--format table --config " + f.dir.file("pipeline.yaml") + " " +
                            f.dir.file("objects/mug.ply"));
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const auto out = lines(r.out);
  ASSERT_GE(out.size(), 2u) << r.out;
  EXPECT_EQ(out[0].rfind("file", 0), 0u) << out[0];
  EXPECT_NE(out[0].find("class"), std::string::npos);
  EXPECT_NE(out[1].find("mug.ply"), std::string::npos) << out[1];
  EXPECT_NE(out[1].find(" mug "), std::string::npos) << out[1];
  EXPECT_EQ(r.out.find('{'), std::string::npos) << r.out;
}

TEST(ClassifyApp, BadConfigIsOneErrorLine)
{
  Fixture f;
  writeFile(f.dir.file("bad.yaml"), "filters:\n  - type: smooth\n");
  const auto r =
      f.classify("--config " + f.dir.file("bad.yaml") + " " + f.dir.file("objects/mug.ply"));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("pcl_grasp_classify: error: " + f.dir.file("bad.yaml")), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("'smooth'"), std::string::npos) << r.err;
}

TEST(ClassifyApp, HelpExitsZero)
{
  Fixture f;
  const auto r = f.classify("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("--format"), std::string::npos);
}

TEST(ClassifyApp, ManifestGivesUnitsAndUpPerFile)
{
  Fixture f;
  // The mug in millimetres with +Y up: p_file = 1000 * Rx(-90deg) * p_upright.
  auto mesh = pcl_grasp_test::mugMesh();
  mesh.transform(Eigen::Affine3f(Eigen::Scaling(1000.f)) *
                 Eigen::AngleAxisf(-static_cast<float>(M_PI) / 2, Eigen::Vector3f::UnitX()));
  pcl_grasp::io::writePlyMesh(f.dir.file("mug_mm.ply"), mesh);
  writeFile(f.dir.file("manifest.tsv"), "path\tlabel\tR\tscale_to_m\n"
                                        "mug_mm.ply\tmug\t1,0,0,0,0,-1,0,1,0\t0.001\n");
  const auto r = f.classify("--config " + f.dir.file("pipeline.yaml") + " --manifest " +
                            f.dir.file("manifest.tsv"));
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const auto out = lines(r.out);
  ASSERT_EQ(out.size(), 1u) << r.out;
  const auto json = parseJson(out[0]);
  EXPECT_EQ(json.get<std::string>("file"), "mug_mm.ply");
  EXPECT_EQ(json.get<std::string>("expected"), "mug");
  EXPECT_EQ(json.get<std::string>("class"), "mug");
  // Reported in the file's axes (metres): the height of the grasp is along +Y.
  std::vector<double> position;
  for (const auto& value : json.get_child("grasp.position"))
    position.push_back(value.second.get_value<double>());
  ASSERT_EQ(position.size(), 3u);
  EXPECT_GT(position[1], 0.0);
  EXPECT_LT(position[1], 0.095);
}
