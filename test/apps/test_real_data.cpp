// pcl_grasp_eval --real and pcl_grasp_train --real on a tiny generated dataset: meshes written as
// PLY files, "real" views written as PCD files from generated objects, in both manifest layouts.
#include "mesh_manifest.h"
#include "test_support.h"

#include <pcl_grasp/filters/mesh_sampler.h>
#include <pcl_grasp/io/ply_writer.h>
#include <pcl_grasp/synthetic/household_objects.h>

#include <pcl/io/pcd_io.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <sstream>
#include <string>

using pcl_grasp_test::appPath;
using pcl_grasp_test::readFile;
using pcl_grasp_test::runCommand;
using pcl_grasp_test::TempDir;
namespace synthetic = pcl_grasp::synthetic;

namespace
{
std::string
quoted(const std::string& text)
{
  return "'" + text + "'";
}

class RealDataSets : public ::testing::Test
{
protected:
  void
  SetUp() override
  {
    namespace fs = std::filesystem;
    fs::create_directories(dir_.path() / "objects");
    fs::create_directories(dir_.path() / "real_views");
    fs::create_directories(dir_.path() / "real_segments");
    pcl_grasp_test::MeshManifest manifest(dir_);
    const auto add = [&](const std::string& name, const std::string& label,
                         const pcl_grasp::TriangleMesh& mesh) { manifest.add(name, label, mesh); };
    for (int i = 0; i < 4; ++i) {
      const float s = 1.f + 0.1f * static_cast<float>(i);
      synthetic::BottleParameters bottle;
      bottle.body_radius *= s;
      bottle.body_height *= s;
      add("bottle" + std::to_string(i), "bottle", synthetic::makeBottle(bottle));
      synthetic::BowlParameters bowl;
      bowl.top_radius *= s;
      bowl.base_radius *= s;
      add("bowl" + std::to_string(i), "plate", synthetic::makeBowl(bowl));
      synthetic::MugParameters mug;
      mug.radius *= s;
      mug.height *= s;
      add("mug" + std::to_string(i), "mug", synthetic::makeMug(mug));
    }
    manifest.write();

    // real_views layout: category and instance columns.
    std::ostringstream views;
    views << "file\tcategory\tinstance\tview\tn_points\tlabel\tambiguous\toccluded\theight_m\t"
             "width_m\tup_normal_camera\tcamera_in_table_frame\tnote\n";
    int seed = 1;
    const auto view = [&](const std::string& category, int instance, const std::string& label,
                          int ambiguous, const pcl_grasp::TriangleMesh& mesh) {
      const std::string file = category + "_" + std::to_string(instance) + "_1_" +
                               std::to_string(seed) + ".pcd";
      writeCloud("real_views/" + file, mesh);
      views << file << '\t' << category << '\t' << instance << "\t1_" << seed << "\t\t" << label
            << '\t' << ambiguous << "\t0\t\t\t\t\ta view\n";
    };
    synthetic::BottleParameters bottle;
    synthetic::MugParameters mug;
    for (int k = 0; k < 2; ++k) {
      view("water_bottle", 1, "bottle", 0, synthetic::makeBottle(bottle));
      view("water_bottle", 2, "bottle", 0, synthetic::makeBottle(bottle));
      view("coffee_mug", 1, "mug", 0, synthetic::makeMug(mug));
      view("ball", 1, "other", 0, synthetic::makeBox());
    }
    view("coffee_mug", 1, "mug_hidden_handle", 0, synthetic::makeMug(mug));
    view("coffee_mug", 1, "mug", 1, synthetic::makeMug(mug));
    view("coffee_mug", 2, "mug", 0, synthetic::makeMug(mug));
    view("ball", 2, "other", 0, synthetic::makeBox());
    pcl_grasp_test::writeFile(dir_.file("real_views/manifest.tsv"), views.str());

    // real_segments layout: no instance column; the notes name the objects.
    std::ostringstream segments;
    segments << "file\tscene\tsplit\tobject_id\tn_points\tlabel\tambiguous\toccluded\theight_m\t"
                "width_m\tup_normal_camera\tcamera_in_table_frame\tnote\n";
    const auto segment = [&](const std::string& file, const std::string& label, int ambiguous,
                             const std::string& note, const pcl_grasp::TriangleMesh& mesh) {
      writeCloud("real_segments/" + file, mesh);
      segments << file << "\tscene.pcd\tlearn\t2\t\t" << label << '\t' << ambiguous
               << "\t0\t\t\t\t\t" << note << '\n';
    };
    synthetic::BowlParameters bowl;
    synthetic::CanParameters can;
    segment("s1_obj2.pcd", "plate", 0, "white bowl, upright", synthetic::makeBowl(bowl));
    segment("s2_obj2.pcd", "plate", 0, "white bowl upside-down", synthetic::makeBowl(bowl));
    segment("s2_obj3.pcd", "bottle", 0, "tea can, upright", synthetic::makeCan(can));
    segment("s2_obj4.pcd", "mug_hidden_handle", 0, "plain mug, upright", synthetic::makeMug(mug));
    segment("s3_obj2.pcd", "bottle", 1, "wide tin, upright; ambiguous", synthetic::makeCan(can));
    pcl_grasp_test::writeFile(dir_.file("real_segments/manifest.tsv"), segments.str());
  }

  /** A view of the mesh's surface, 800 points, the camera in the VIEWPOINT. */
  void
  writeCloud(const std::string& relative, const pcl_grasp::TriangleMesh& mesh)
  {
    pcl_grasp::MeshSampler sampler;
    sampler.setInputMesh(std::make_shared<pcl_grasp::TriangleMesh>(mesh));
    sampler.setParameters({800, static_cast<std::uint32_t>(++clouds_)});
    pcl::PointCloud<pcl::PointXYZ> cloud;
    sampler.sample(cloud);
    cloud.sensor_origin_ = Eigen::Vector4f(-0.7f, 0.f, 0.5f, 0.f);
    ASSERT_EQ(pcl::io::savePCDFileBinary(dir_.file(relative), cloud), 0);
  }

  std::string
  reals() const
  {
    return " --real " + quoted(dir_.file("real_views/manifest.tsv")) + " --real " +
           quoted(dir_.file("real_segments/manifest.tsv"));
  }

  int
  run(const std::string& app, const std::string& arguments, std::string& output) const
  {
    return runCommand(appPath(app) + " --manifest " + quoted(dir_.file("manifest.tsv")) + " " +
                          arguments,
                      output);
  }

  TempDir dir_;
  int clouds_ = 0;
};

boost::property_tree::ptree
readJson(const std::string& path)
{
  boost::property_tree::ptree tree;
  std::istringstream text(readFile(path));
  boost::property_tree::read_json(text, tree);
  return tree;
}

int
count(const boost::property_tree::ptree& set, const char* field)
{
  return set.get<int>(field);
}
}  // namespace

TEST_F(RealDataSets, EvalTestsEachInstanceAndCountsHiddenHandlesApart)
{
  const std::string json = dir_.file("real.json"), markdown = dir_.file("real.md");
  std::string output;
  ASSERT_EQ(run("pcl_grasp_eval", "--signatures ours,esf --kernels linear --splits none "
                                  "--points 1000 --partial-views 1 --no-grid -q --json " +
                                      quoted(json) + " -o " + quoted(markdown) + reals(),
                output),
            0)
      << output;
  const auto tree = readJson(json);
  const auto& real = tree.get_child("real");
  ASSERT_EQ(real.size(), 2u);  // ours, esf; 3 classes only
  for (const auto& [key, row] : real) {
    EXPECT_EQ(row.get<std::string>("objects"), "3 classes");
    EXPECT_TRUE(row.get<bool>("real_training"));
    const auto& views = row.get_child("sets.real_views");
    const auto& segments = row.get_child("sets.real_segments");
    const auto& pooled = row.get_child("sets.pooled");
    // Views: 4 bottles and 3 handle mugs scored; the hidden-handle mug apart; the ambiguous mug
    // and (without --other) the balls not at all.
    EXPECT_EQ(count(views, "class_total"), 7);
    EXPECT_EQ(count(views, "total"), 7);
    EXPECT_EQ(count(views, "other_total"), 0);
    EXPECT_EQ(count(segments, "class_total"), 3);
    EXPECT_EQ(count(pooled, "class_total"), 10);
    int hidden = 0;
    for (const auto& [answer, n] : pooled.get_child("hidden_handle"))
      hidden += n.get_value<int>();
    EXPECT_EQ(hidden, 2);
    EXPECT_LE(count(pooled, "class_correct"), 10);
    // One model per tested instance: 2 bottles and 2 mugs of the views, the segments' bowl, can
    // and (hidden-handle) mug.
    const auto& models = row.get_child("parameters");
    ASSERT_EQ(models.size(), 7u);
    for (const auto& [k, model] : models) {
      const auto instance = model.get<std::string>("instance");
      const int real_rows = model.get<int>("real_training_rows");
      // 10 real training rows in all, less the tested instance's own.
      const int own = instance == "real_views/water_bottle_1"   ? 2
                      : instance == "real_views/water_bottle_2" ? 2
                      : instance == "real_views/coffee_mug_1"   ? 2
                      : instance == "real_views/coffee_mug_2"   ? 1
                      : instance == "real_segments/white bowl"  ? 2
                      : instance == "real_segments/tea can"     ? 1
                      : instance == "real_segments/plain mug"   ? 0
                                                                : -100;
      EXPECT_EQ(real_rows, 10 - own) << instance;
    }
  }
  const std::string md = readFile(markdown);
  EXPECT_NE(md.find("## Real data by instance"), std::string::npos) << md;
  EXPECT_NE(md.find("`real_segments/white bowl` 2, 2;"), std::string::npos) << md;
  EXPECT_NE(md.find("`real_views/coffee_mug_1` 4, 3;"), std::string::npos) << md;
  EXPECT_NE(md.find("| ours | linear | 3 classes | real_views |"), std::string::npos) << md;
  EXPECT_NE(md.find("| esf | linear | 3 classes | pooled |"), std::string::npos) << md;
}

TEST_F(RealDataSets, EvalWithOtherRejectsAndWithoutRealTrainingUsesOneModel)
{
  const std::string json = dir_.file("other.json");
  std::string output;
  ASSERT_EQ(run("pcl_grasp_eval", "--signatures ours --kernels linear --splits none --other "
                                  "--rejection-margin 0 --points 1000 --partial-views 1 -q "
                                  "-o /dev/null --json " +
                                      quoted(json) + reals(),
                output),
            0)
      << output;
  auto real = readJson(json).get_child("real");
  ASSERT_EQ(real.size(), 2u);  // 3 classes, 3 classes + other
  const auto& with_other = std::next(real.begin())->second;
  EXPECT_EQ(with_other.get<std::string>("objects"), "3 classes + other");
  EXPECT_EQ(count(with_other.get_child("sets.real_views"), "other_total"), 3);
  EXPECT_EQ(count(with_other.get_child("sets.real_views"), "total"), 10);
  EXPECT_EQ(count(with_other.get_child("sets.pooled"), "total"), 13);
  EXPECT_EQ(with_other.get_child("parameters").size(), 9u);  // + ball_1, ball_2

  ASSERT_EQ(run("pcl_grasp_eval", "--signatures ours --kernels linear --splits none "
                                  "--no-real-training --points 1000 --partial-views 1 -q "
                                  "-o /dev/null --json " +
                                      quoted(json) + reals(),
                output),
            0)
      << output;
  real = readJson(json).get_child("real");
  ASSERT_EQ(real.size(), 1u);
  const auto& row = real.begin()->second;
  EXPECT_FALSE(row.get<bool>("real_training"));
  ASSERT_EQ(row.get_child("parameters").size(), 1u);
  EXPECT_EQ(row.get_child("parameters").begin()->second.get<int>("real_training_rows"), 0);
  EXPECT_EQ(count(row.get_child("sets.pooled"), "class_total"), 10);
}

TEST_F(RealDataSets, EvalBadRealManifestOrNoProtocolIsAnError)
{
  std::string output;
  pcl_grasp_test::writeFile(dir_.file("bad.tsv"), "file\tinstance\tlabel\na.pcd\t1\tmug\n");
  EXPECT_EQ(run("pcl_grasp_eval", "--splits none -q --real " + quoted(dir_.file("bad.tsv")),
                output),
            1)
      << output;
  EXPECT_NE(output.find("'category'"), std::string::npos) << output;
  EXPECT_EQ(run("pcl_grasp_eval", "--splits none -q", output), 1) << output;
  EXPECT_NE(output.find("--splits none"), std::string::npos) << output;
}

TEST_F(RealDataSets, TrainAddsTheScorableRealViews)
{
  std::string output;
  ASSERT_EQ(run("pcl_grasp_train", "-o " + quoted(dir_.file("bundle")) +
                                       " --points 1000 --partial-views 1 --folds 2 -q" + reals(),
                output),
            0)
      << output;
  // Views: 4 bottles, 3 handle mugs; segments: 2 bowls, 1 can (no hidden-handle mug, no
  // ambiguous view, no other without --other).
  EXPECT_NE(output.find("(10 real)"), std::string::npos) << output;
  EXPECT_NE(readFile(dir_.file("bundle/metadata.yaml")).find("real_rows: \"10\""), std::string::npos)
      << readFile(dir_.file("bundle/metadata.yaml"));
  ASSERT_EQ(run("pcl_grasp_train", "-o " + quoted(dir_.file("bundle_other")) +
                                       " --other --points 1000 --partial-views 1 --folds 2 -q" +
                                       reals(),
                output),
            0)
      << output;
  EXPECT_NE(output.find("(13 real)"), std::string::npos) << output;
}
