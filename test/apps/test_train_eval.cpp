#include "json_lines.h"
#include "mesh_manifest.h"
#include "test_support.h"

#include <pcl_grasp/io/ply_writer.h>
#include <pcl_grasp/synthetic/household_objects.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using pcl_grasp_test::appPath;
using pcl_grasp_test::nonEmptyLines;
using pcl_grasp_test::readFile;
using pcl_grasp_test::runCommand;
using pcl_grasp_test::TempDir;
namespace synthetic = pcl_grasp::synthetic;

namespace
{
/** A dataset of generated meshes, 4 objects per class in different sizes, and its manifest.tsv
 * with the columns of the project's dataset manifest. */
class TinyDataset : public ::testing::Test
{
protected:
  void
  SetUp() override
  {
    std::filesystem::create_directories(dir_.path() / "objects");
    pcl_grasp_test::MeshManifest manifest(dir_);
    const auto add = [&](const std::string& name, const std::string& label,
                         const pcl_grasp::TriangleMesh& mesh) { manifest.add(name, label, mesh); };
    synthetic::GlassParameters glass;
    add("glass", "bottle", synthetic::makeGlass(glass));
    synthetic::BottleParameters bottle;
    add("bottle", "bottle", synthetic::makeBottle(bottle));
    bottle.body_radius = 0.04f;
    bottle.body_height = 0.18f;
    bottle.neck_radius = 0.015f;
    add("bottle_large", "bottle", synthetic::makeBottle(bottle));
    synthetic::CanParameters can;
    add("can", "bottle", synthetic::makeCan(can));

    synthetic::BowlParameters bowl;
    add("bowl", "plate", synthetic::makeBowl(bowl));
    bowl.top_radius = 0.09f;
    bowl.base_radius = 0.04f;
    bowl.height = 0.07f;
    add("bowl_large", "plate", synthetic::makeBowl(bowl));
    synthetic::PlateParameters plate;
    add("plate", "plate", synthetic::makePlate(plate));
    plate.radius = 0.1f;
    plate.well_radius = 0.065f;
    plate.rim_width = 0.02f;
    add("plate_small", "plate", synthetic::makePlate(plate));

    synthetic::MugParameters mug;
    add("mug", "mug", synthetic::makeMug(mug));
    mug.radius = 0.045f;
    mug.height = 0.1f;
    add("mug_wide", "mug", synthetic::makeMug(mug));
    mug.radius = 0.035f;
    mug.height = 0.085f;
    mug.handle_major_radius = 0.024f;
    mug.handle_height = 0.045f;
    add("mug_small", "mug", synthetic::makeMug(mug));
    mug.radius = 0.04f;
    mug.height = 0.11f;
    mug.handle_major_radius = 0.03f;
    mug.handle_height = 0.06f;
    add("mug_tall", "mug", synthetic::makeMug(mug));
    // Rows that must not be scored: an ambiguous one and a broken one whose file is missing.
    pcl_grasp::io::writePlyMesh(dir_.file("objects/box_ambiguous.ply"), synthetic::makeBox());
    manifest.addRows(
        "objects/box_ambiguous.ply\tmug\t1\tok\t+Z\t1,0,0,0,1,0,0,0,1\t1\t1\t0\t0\t\t"
        "generated\t-\t-\t-\tnone\ta handle?\n"
        "objects/missing.ply\tbottle\t0\tbroken\t+Z\t1,0,0,0,1,0,0,0,1\t1\t1\t0\t0\t\t"
        "generated\t-\t-\t-\tnone\ta fragment\n");
    manifest.write();
  }

  std::string
  manifest_path() const
  {
    return dir_.file("manifest.tsv");
  }

  int
  run(const std::string& app, const std::string& arguments, std::string& output) const
  {
    return runCommand(appPath(app) + " " + arguments, output);
  }

  TempDir dir_;
};

std::string
quoted(const std::string& text)
{
  return "'" + text + "'";
}

}  // namespace

TEST_F(TinyDataset, TrainWritesABundleAndPrintsTheCvAccuracy)
{
  const std::string bundle = dir_.file("bundle");
  std::string output;
  const int status = run("pcl_grasp_train",
                         "--manifest " + quoted(manifest_path()) + " -o " + quoted(bundle) +
                             " --points 1000 --partial-views 1 --folds 2 -q",
                         output);
  ASSERT_EQ(status, 0) << output;
  for (const char* file : {"bottle.svm", "plate.svm", "mug.svm", "scaling.txt", "signature.txt",
                           "metadata.yaml"})
    EXPECT_TRUE(std::filesystem::is_regular_file(std::filesystem::path(bundle) / file)) << file;
  EXPECT_NE(output.find("2-fold CV accuracy "), std::string::npos) << output;
  // The ambiguous and the broken row are left out.
  EXPECT_NE(output.find("12 objects (bottle 4, mug 4, plate 4)"), std::string::npos) << output;
  EXPECT_EQ(output.find("warning"), std::string::npos) << output;
  EXPECT_NE(readFile(bundle + "/metadata.yaml").find("cv_accuracy"), std::string::npos);
}

TEST_F(TinyDataset, TrainFiltersRunsAPipelineFilesFiltersOnEveryView)
{
  // The same voxel grid given as a pipeline file's filters: list and as --voxel-leaf trains the
  // same model; the metadata says which was used.
  const std::string config = dir_.file("filters.yaml");
  {
    std::ofstream out(config);
    out << "filters:\n  - {type: voxel_grid, leaf_size_m: 0.004}\n";
  }
  const std::string common = "--manifest " + quoted(manifest_path()) +
                             " --points 1000 --partial-views 1 --folds 2 -q -o ";
  std::string output;
  ASSERT_EQ(run("pcl_grasp_train", common + quoted(dir_.file("a")) + " --voxel-leaf 0.004", output),
            0)
      << output;
  ASSERT_EQ(run("pcl_grasp_train", common + quoted(dir_.file("b")) + " --filters " + quoted(config),
                output),
            0)
      << output;
  EXPECT_EQ(readFile(dir_.file("a") + "/mug.svm"), readFile(dir_.file("b") + "/mug.svm"));
  EXPECT_NE(readFile(dir_.file("b") + "/metadata.yaml").find("filters=" + config + " (voxel_grid)"),
            std::string::npos)
      << readFile(dir_.file("b") + "/metadata.yaml");

  EXPECT_EQ(run("pcl_grasp_train", common + quoted(dir_.file("c")) + " --filters " +
                                       quoted(dir_.file("missing.yaml")),
                output),
            1);
  EXPECT_NE(output.find("missing.yaml"), std::string::npos) << output;
}

TEST_F(TinyDataset, TrainWithoutOutputFails)
{
  std::string output;
  EXPECT_NE(run("pcl_grasp_train", "--manifest " + quoted(manifest_path()) + " -q", output), 0)
      << output;
  EXPECT_NE(output.find("pcl_grasp_train: error: "), std::string::npos) << output;
  EXPECT_NE(output.find("--output"), std::string::npos) << output;
}

TEST_F(TinyDataset, TrainUnknownKernelIsAnErrorNamingIt)
{
  std::string output;
  EXPECT_EQ(run("pcl_grasp_train", "--manifest " + quoted(manifest_path()) + " -o " +
                                       quoted(dir_.file("bundle")) + " -q --kernel cubic",
                output),
            1)
      << output;
  EXPECT_NE(output.find("pcl_grasp_train: error: "), std::string::npos) << output;
  EXPECT_NE(output.find("cubic"), std::string::npos) << output;
}

TEST_F(TinyDataset, EvalWritesJsonAndMarkdown)
{
  const std::string json = dir_.file("results.json"), markdown = dir_.file("results.md");
  std::string output;
  const int status = run("pcl_grasp_eval",
                         "--manifest " + quoted(manifest_path()) +
                             " --signatures ours --kernels linear --splits cv --folds 2"
                             " --points 1000 --partial-views 1 --no-grid -q --json " +
                             quoted(json) + " -o " + quoted(markdown),
                         output);
  ASSERT_EQ(status, 0) << output;

  boost::property_tree::ptree tree;
  std::istringstream json_text(readFile(json));
  ASSERT_NO_THROW(boost::property_tree::read_json(json_text, tree)) << readFile(json);
  EXPECT_EQ(tree.get<int>("objects"), 12);
  const auto& results = tree.get_child("results");
  ASSERT_EQ(results.size(), 2u);  // full and partial views
  for (const auto& [key, result] : results) {
    EXPECT_EQ(result.get<std::string>("signature"), "ours");
    EXPECT_EQ(result.get<std::string>("kernel"), "linear");
    EXPECT_EQ(result.get<std::string>("split"), "cv");
    for (const char* field : {"accuracy", "accuracy_mean", "object_accuracy"}) {
      const double value = result.get<double>(field);
      EXPECT_GE(value, 0.0) << field;
      EXPECT_LE(value, 1.0) << field;
    }
    EXPECT_GT(result.get<int>("test_rows"), 0);
  }

  const std::string md = readFile(markdown);
  EXPECT_NE(md.find("| 3 classes | cv | full | ours | linear |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 3 classes | cv | partial | ours | linear |"), std::string::npos) << md;
}

TEST_F(TinyDataset, EvalTestsTheViewsOfTheTestRenderer)
{
  const std::string json = dir_.file("results.json");
  std::string output;
  const int status = run("pcl_grasp_eval",
                         "--manifest " + quoted(manifest_path()) +
                             " --signatures ours --kernels linear --splits cv --folds 2 --views "
                             "partial --points 1000 --partial-views 2 --no-grid -q --renderers "
                             "scanner,hpr --noise-scale-min 0.5 --noise-scale-max 2 "
                             "--test-renderer hpr --json " +
                             quoted(json),
                         output);
  ASSERT_EQ(status, 0) << output;
  boost::property_tree::ptree tree;
  std::istringstream json_text(readFile(json));
  ASSERT_NO_THROW(boost::property_tree::read_json(json_text, tree)) << readFile(json);
  EXPECT_EQ(tree.get<std::string>("renderers"), "scanner,hpr");
  EXPECT_EQ(tree.get<std::string>("test_renderer"), "hpr");
  const auto& results = tree.get_child("results");
  ASSERT_EQ(results.size(), 1u);
  // 12 objects x 2 HPR views: tested, or (a mug view that does not show its handle) tested apart.
  int apart = 0;
  for (const auto& [label, n] : results.begin()->second.get_child("hidden_handle_views"))
    apart += n.get_value<int>();
  EXPECT_EQ(results.begin()->second.get<int>("test_rows") + apart, 24);
}

TEST_F(TinyDataset, EvalSensorArtefactsReachTheReportAndTheIdealTestNeedsATestRenderer)
{
  const std::string markdown = dir_.file("artefacts.md");
  std::string output;
  const std::string common = "--manifest " + quoted(manifest_path()) +
                             " --signatures ours --kernels linear --splits cv --folds 2 --views "
                             "partial --points 1000 --partial-views 2 --no-grid -q ";
  int status = run("pcl_grasp_eval",
                   common + "--elevation-min 5 --max-incidence 80 --edge-shadow 3 --min-height "
                            "0.01 --test-renderer scanner --test-without-artefacts -o " +
                       quoted(markdown),
                   output);
  ASSERT_EQ(status, 0) << output;
  const std::string md = readFile(markdown);
  EXPECT_NE(md.find("elevation 5-60 deg, grazing dropout above 80 deg, edge shadow 3 px, points "
                    "from 0.01 m above the table"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("tested partial views by scanner only (ideal camera)"), std::string::npos)
      << md;

  status = run("pcl_grasp_eval", common + "--test-without-artefacts", output);
  EXPECT_EQ(status, 1) << output;
  EXPECT_NE(output.find("--test-without-artefacts needs --test-renderer"), std::string::npos)
      << output;
  status = run("pcl_grasp_eval", common + "--edge-shadow 40", output);
  EXPECT_EQ(status, 1) << output;
  EXPECT_NE(output.find("edge_shadow_px"), std::string::npos) << output;
}

TEST_F(TinyDataset, EvalMissingManifestIsOneErrorLineNamingIt)
{
  const std::string missing = dir_.file("no_such_manifest.tsv");
  std::string output;
  const int status =
      run("pcl_grasp_eval", "--manifest " + quoted(missing) + " --signatures ours -q", output);
  EXPECT_EQ(status, 1) << output;
  const auto text = nonEmptyLines(output);
  ASSERT_EQ(text.size(), 1u) << output;
  EXPECT_EQ(text[0].rfind("pcl_grasp_eval: error: ", 0), 0u) << output;
  EXPECT_NE(text[0].find(missing), std::string::npos) << output;
}

TEST_F(TinyDataset, EvalUnknownNamesAreErrorsNamingThem)
{
  for (const std::string option :
       {"--signatures nosuchsig", "--kernels nosuchkernel", "--splits nosuchsplit",
        "--renderers nosuchrenderer", "--test-renderer nosuchrenderer"}) {
    std::string output;
    const int status =
        run("pcl_grasp_eval", "--manifest " + quoted(manifest_path()) + " -q " + option, output);
    EXPECT_EQ(status, 1) << option << ": " << output;
    const std::string name = option.substr(option.find(' ') + 1);
    EXPECT_NE(output.find("pcl_grasp_eval: error: "), std::string::npos) << output;
    EXPECT_NE(output.find(name), std::string::npos) << output;
  }
}
