// The scene paths of the apps: pcl_grasp_classify --scene, pcl_grasp_viewer --scene and
// pcl_grasp_eval_scenes, on a synthetic labelled frame written as a PCD.
#include "../pipeline/scene_test_helpers.h"
#include "json_lines.h"
#include "test_support.h"

#include <pcl_grasp/io/scene_loader.h>
#include <pcl_grasp/pipeline/scene_pipeline.h>

#include <pcl/io/pcd_io.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <opencv2/imgcodecs.hpp>

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace
{
namespace pt = boost::property_tree;
using pcl_grasp_test::AppRun;
using pcl_grasp_test::nonEmptyLines;
using pcl_grasp_test::parseJson;
using pcl_grasp_test::TempDir;
using pcl_grasp_test::writeFile;

/** The three-object frame with mOSD-style labels (1 the table's top, 10 (k + 1) object k) as
 * frame.pcd, the small bundle and a configuration whose scene section keeps every surface. */
struct Fixture
{
  TempDir dir;
  Fixture()
  {
    pcl_grasp_test::saveSmallBundle(dir.file("model"));
    writeFile(dir.file("pipeline.yaml"),
              "filters:\n  - type: voxel_grid\n    leaf_size_m: 0.003\n"
              "signature: ours\nmodel: model\n"
              "scene:\n  table: {up: [0, -1, 0]}\n  objects: {min_surface_points: 1}\n");
    const auto& scene = pcl_grasp_test::threeObjectScene();
    pcl::PointCloud<pcl::PointXYZRGBL> labelled;
    pcl::copyPointCloud(*scene.cloud, labelled);
    for (std::size_t i = 0; i < labelled.size(); ++i) {
      const Eigen::Vector3f p = (*scene.cloud)[i].getVector3fMap();
      const int l = scene.labels[i];
      labelled[i].label =
          l > 0 ? 10u * static_cast<std::uint32_t>(l + 1)
                : l == 0 && std::abs(scene.table_plane.head<3>().dot(p) + scene.table_plane[3]) <
                                1e-4f
                      ? 1u
                      : 0u;
    }
    pcl::io::savePCDFileBinaryCompressed(dir.file("frame.pcd"), labelled);
  }

  AppRun
  run(const std::string& app, const std::string& arguments) const
  {
    return pcl_grasp_test::runApp(dir, app, "--config " + dir.file("pipeline.yaml") + " " +
                                                arguments);
  }
};

TEST(ClassifySceneApp, OneJsonLinePerFrameAsTheLibraryGivesIt)
{
  Fixture fixture;
  const AppRun run = fixture.run("pcl_grasp_classify", "--scene --indices " +
                                                           fixture.dir.file("frame.pcd"));
  ASSERT_EQ(run.status, 0) << run.err;
  const auto out = nonEmptyLines(run.out);
  ASSERT_EQ(out.size(), 1u) << run.out;
  const pt::ptree tree = parseJson(out[0]);
  // The library on the same file, with the same configuration.
  pcl_grasp::ScenePipeline<pcl::PointXYZRGBA> pipeline(
      pcl_grasp::loadPipelineConfig(fixture.dir.file("pipeline.yaml")));
  const auto expected = pipeline.run(pcl_grasp::io::loadScene(fixture.dir.file("frame.pcd")));
  ASSERT_EQ(expected.objects.size(), 3u);
  const auto& objects = tree.get_child("objects");
  ASSERT_EQ(objects.size(), expected.objects.size());
  std::size_t k = 0;
  for (const auto& item : objects) {
    const auto& object = expected.objects[k++];
    std::vector<int> indices;
    for (const auto& index : item.second.get_child("indices"))
      indices.push_back(index.second.get_value<int>());
    EXPECT_EQ(indices, std::vector<int>(object.segment.indices.begin(),
                                        object.segment.indices.end()));
    EXPECT_EQ(item.second.get<std::string>("class"), object.result.label);
    ASSERT_TRUE(object.has_grasp);
    std::vector<float> position;
    for (const auto& v : item.second.get_child("grasp.position"))
      position.push_back(v.second.get_value<float>());
    ASSERT_EQ(position.size(), 3u);
    EXPECT_NEAR(position[0], object.grasp.position.x(), 1e-5f);
    EXPECT_NEAR(position[2], object.grasp.position.z(), 1e-5f);
  }
  EXPECT_EQ(tree.get<int>("table.inliers"), static_cast<int>(expected.table.inliers.size()));
  EXPECT_NE(run.err.find("1 frames, 1 ok, 0 failed; 3 objects"), std::string::npos) << run.err;
}

TEST(ClassifySceneApp, TableFormatBadFilesAndBadOptions)
{
  Fixture fixture;
  AppRun run = fixture.run("pcl_grasp_classify", "--scene --format table " +
                                                     fixture.dir.file("frame.pcd"));
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("3 objects"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("grasp_position_m"), std::string::npos) << run.out;

  writeFile(fixture.dir.file("broken.pcd"), "VERSION 0.7\nFIELDS x\n");
  run = fixture.run("pcl_grasp_classify", "--scene " + fixture.dir.file("broken.pcd") + " " +
                                              fixture.dir.file("frame.pcd"));
  EXPECT_EQ(run.status, 1);
  const auto out = nonEmptyLines(run.out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_TRUE(parseJson(out[0]).count("error"));
  EXPECT_EQ(parseJson(out[1]).get_child("objects").size(), 3u);
  EXPECT_EQ(nonEmptyLines(run.err).size(), 2u) << run.err;  // one error line, the totals

  for (const std::string bad : {"--indices " + fixture.dir.file("frame.pcd"),
                                "--scene --units mm " + fixture.dir.file("frame.pcd"),
                                "--scene --no-sensor-origin " + fixture.dir.file("frame.pcd")}) {
    run = fixture.run("pcl_grasp_classify", bad);
    EXPECT_EQ(run.status, 1) << bad;
    EXPECT_EQ(nonEmptyLines(run.err).size(), 1u) << run.err;
  }
}

TEST(ViewerSceneApp, WritesTheFigure)
{
  Fixture fixture;
  const AppRun run = fixture.run("pcl_grasp_viewer", "--scene " + fixture.dir.file("frame.pcd") +
                                                         " -o " + fixture.dir.file("scene.png"));
  ASSERT_EQ(run.status, 0) << run.err;
  const cv::Mat image = cv::imread(fixture.dir.file("scene.png"));
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 640);  // two panels of the 320 x 240 frame
  EXPECT_GT(image.rows, 240);
  const AppRun two = fixture.run("pcl_grasp_viewer", "--scene " + fixture.dir.file("frame.pcd") +
                                                         " " + fixture.dir.file("frame.pcd") +
                                                         " -o " + fixture.dir.file("x.png"));
  EXPECT_EQ(two.status, 1);
}

TEST(EvalScenesApp, InProcessAndFromClassifyJsonAgree)
{
  Fixture fixture;
  writeFile(fixture.dir.file("manifest.tsv"),
            "file\tscene\tobject_id\tlabel\tambiguous\toccluded\n"
            "a.pcd\tx/frame.pcd\t2\tbottle\t0\t0\n"
            "b.pcd\tx/frame.pcd\t3\tmug\t0\t0\n"
            "c.pcd\tx/frame.pcd\t4\tplate\t0\t0\n");
  const AppRun direct =
      fixture.run("pcl_grasp_eval_scenes", "--manifest " + fixture.dir.file("manifest.tsv") + " " +
                                               fixture.dir.file("frame.pcd"));
  ASSERT_EQ(direct.status, 0) << direct.err;
  EXPECT_NE(direct.out.find("apart: found with IoU >= 0.5 | 3 of 3"), std::string::npos)
      << direct.out;
  EXPECT_NE(direct.out.find("| frames, tables found | 1, 1 |"), std::string::npos);
  const AppRun classify = fixture.run("pcl_grasp_classify", "--scene --indices " +
                                                                fixture.dir.file("frame.pcd"));
  ASSERT_EQ(classify.status, 0) << classify.err;
  writeFile(fixture.dir.file("classify.jsonl"), classify.out);
  const AppRun from_json = pcl_grasp_test::runApp(
      fixture.dir, "pcl_grasp_eval_scenes",
      "--manifest " + fixture.dir.file("manifest.tsv") + " --classify-json " +
          fixture.dir.file("classify.jsonl") + " " + fixture.dir.file("frame.pcd"));
  ASSERT_EQ(from_json.status, 0) << from_json.err;
  // The same tables but for the times.
  const auto withoutTimes = [](const std::string& markdown) {
    std::string out;
    for (const auto& line : nonEmptyLines(markdown))
      if (line.find("frame time") == std::string::npos && line.find("| frame.pcd | 0.") != 0)
        out += line.substr(0, line.rfind('|', line.size() - 2)) + "\n";
    return out;
  };
  EXPECT_EQ(withoutTimes(from_json.out), withoutTimes(direct.out));
}

}  // namespace
