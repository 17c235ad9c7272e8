#include "../pipeline/pipeline_test_helpers.h"
#include "json_lines.h"
#include "test_support.h"

#include <pcl_grasp/filters/virtual_scanner.h>
#include <pcl_grasp/io/ply_writer.h>

#include <pcl/io/pcd_io.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <gtest/gtest.h>

#include <sstream>
#include <utility>
#include <string>
#include <vector>

using pcl_grasp_test::nonEmptyLines;
using pcl_grasp_test::parseJson;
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

}  // namespace

TEST(ClassifyApp, PrintsOneJsonObjectPerFile)
{
  Fixture f;
  const auto r = f.classify("--config " + f.dir.file("pipeline.yaml") + " " +
                            f.dir.file("objects/bottle.ply") + " " + f.dir.file("objects/mug.ply"));
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const auto out = nonEmptyLines(r.out);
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
  const auto out = nonEmptyLines(r.out);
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
  const auto out = nonEmptyLines(r.out);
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
  const auto out = nonEmptyLines(r.out);
  ASSERT_EQ(out.size(), 1u) << r.out;
  EXPECT_EQ(parseJson(out[0]).get<std::string>("class"), "mug");
}

TEST(ClassifyApp, TableFormat)
{
  Fixture f;
  const auto r = f.classify("--format table --config " + f.dir.file("pipeline.yaml") + " " +
                            f.dir.file("objects/mug.ply"));
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const auto out = nonEmptyLines(r.out);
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
  const auto out = nonEmptyLines(r.out);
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

namespace
{
std::vector<double>
numbers(const boost::property_tree::ptree& array)
{
  std::vector<double> out;
  for (const auto& entry : array)
    out.push_back(entry.second.get_value<double>());
  return out;
}

/** A single view of the generated bottle from a camera at (x, y, 0.45) m, written as a PCD whose
 * VIEWPOINT holds the camera (PCL's writer). */
std::string
writeBottleView(const TempDir& dir, const std::string& name, float x, float y)
{
  pcl_grasp::VirtualScanner scanner;
  scanner.setInputMesh(std::make_shared<pcl_grasp::TriangleMesh>(pcl_grasp_test::bottleMesh()));
  pcl_grasp::VirtualScanner::Parameters parameters;
  parameters.eye = Eigen::Vector3f(x, y, 0.45f);
  parameters.target = Eigen::Vector3f(0.f, 0.f, 0.1f);
  scanner.setParameters(parameters);
  pcl::PointCloud<pcl::PointXYZ> view;
  scanner.scan(view);
  const std::string path = dir.file(name);
  pcl::io::savePCDFileBinary(path, view);
  return path;
}
}  // namespace

TEST(ClassifyApp, TheCameraInAPcdsViewpointReachesTheGraspAndTheJsonLine)
{
  Fixture f;
  // The same bottle seen from -X and from +Y: the grasp comes from the camera's side.
  for (const auto& [x, y] : {std::pair<float, float>{-0.7f, 0.f}, {0.f, 0.7f}}) {
    const std::string view = writeBottleView(f.dir, "view.pcd", x, y);
    const auto r = f.classify("--config " + f.dir.file("pipeline.yaml") + " " + view);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto json = parseJson(nonEmptyLines(r.out).at(0));
    EXPECT_EQ(json.get<std::string>("sensor_origin_source"), "file");
    const auto origin = numbers(json.get_child("sensor_origin"));
    ASSERT_EQ(origin.size(), 3u);
    EXPECT_NEAR(origin[0], x, 1e-6);
    EXPECT_NEAR(origin[1], y, 1e-6);
    EXPECT_NEAR(origin[2], 0.45, 1e-6);
    EXPECT_EQ(numbers(json.get_child("up")), (std::vector<double>{0, 0, 1}));
    const auto approach = numbers(json.get_child("grasp.approach"));
    // The horizontal approach points from the camera towards the bottle.
    EXPECT_GT(-(approach[0] * x + approach[1] * y) / 0.7, 0.9) << r.out;
  }
}

TEST(ClassifyApp, SensorOriginOptionsOverrideOrDropTheFilesCamera)
{
  Fixture f;
  const std::string view = writeBottleView(f.dir, "view.pcd", -0.7f, 0.f);
  const std::string config = "--config " + f.dir.file("pipeline.yaml") + " ";
  const auto given = f.classify(config + "--sensor-origin 0.7,0,0.45 " + view);
  ASSERT_EQ(given.status, 0) << given.err;
  const auto given_json = parseJson(nonEmptyLines(given.out).at(0));
  EXPECT_EQ(given_json.get<std::string>("sensor_origin_source"), "option");
  EXPECT_NEAR(numbers(given_json.get_child("sensor_origin"))[0], 0.7, 1e-6);
  EXPECT_LT(numbers(given_json.get_child("grasp.approach"))[0], -0.9);  // from +X now
  const auto none = f.classify(config + "--no-sensor-origin " + view);
  ASSERT_EQ(none.status, 0) << none.err;
  const auto none_json = parseJson(nonEmptyLines(none.out).at(0));
  EXPECT_EQ(none_json.get<std::string>("sensor_origin_source"), "none");
  EXPECT_EQ(none_json.get<std::string>("sensor_origin"), "null");
  // A vector --up is normalised and reported.
  const auto up = f.classify(config + "--up 0,0,2 " + view);
  ASSERT_EQ(up.status, 0) << up.err;
  EXPECT_EQ(numbers(parseJson(nonEmptyLines(up.out).at(0)).get_child("up")),
            (std::vector<double>{0, 0, 1}));
  for (const std::string bad : {"--sensor-origin 1,2", "--sensor-origin 1,nan,2",
                                "--sensor-origin 1,2,3 --no-sensor-origin", "--up 0,0,0"}) {
    const auto r = f.classify(config + bad + " " + view);
    EXPECT_EQ(r.status, 1) << bad;
    EXPECT_EQ(nonEmptyLines(r.err).size(), 1u) << bad << ": " << r.err;
  }
}
