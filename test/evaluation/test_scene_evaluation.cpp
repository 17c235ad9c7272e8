#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/evaluation/scene_evaluation.h>
#include <pcl_grasp/synthetic/primitives.h>

#include "synthetic_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace
{
using pcl_grasp::ObservedFrame;
using pcl_grasp::ObservedObject;
using pcl_grasp_test::makeSyntheticScene;
using pcl_grasp_test::SyntheticScene;

/** The synthetic scene's labels as the mOSD frames have them: 1 the table's top, 10 (k + 1)
 * object k, 0 the rest (the table's sides). */
std::vector<std::uint32_t>
mosdLabels(const SyntheticScene& scene)
{
  std::vector<std::uint32_t> labels(scene.labels.size(), 0);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (scene.labels[i] > 0)
      labels[i] = 10u * static_cast<std::uint32_t>(scene.labels[i] + 1);
    else if (scene.labels[i] == 0) {
      const Eigen::Vector3f p = (*scene.cloud)[i].getVector3fMap();
      labels[i] = std::abs(scene.table_plane.head<3>().dot(p) + scene.table_plane[3]) < 1e-4f;
    }
  }
  return labels;
}

/** Two cans 15 cm apart and two boxes touching. */
const SyntheticScene&
fourObjects()
{
  static const SyntheticScene scene = makeSyntheticScene(
      {{pcl_grasp::synthetic::makeCylinder(0.035f, 0.12f), {-0.25f, 0.f}},
       {pcl_grasp::synthetic::makeCylinder(0.035f, 0.12f), {-0.1f, 0.f}},
       {pcl_grasp::synthetic::makeBox(0.08f, 0.08f, 0.12f), {0.1f, 0.f}},
       {pcl_grasp::synthetic::makeBox(0.06f, 0.06f, 0.1f), {0.175f, 0.f}}});
  return scene;
}

ObservedObject
clusterOf(const SyntheticScene& scene, std::vector<int> labels)
{
  ObservedObject object;
  for (std::size_t i = 0; i < scene.labels.size(); ++i)
    if (std::find(labels.begin(), labels.end(), scene.labels[i]) != labels.end())
      object.indices.push_back(static_cast<int>(i));
  object.classified = true;
  object.label = "bottle";
  return object;
}

const pcl_grasp::ObjectEvaluation&
objectWithId(const pcl_grasp::FrameEvaluation& frame, int id)
{
  for (const auto& o : frame.objects)
    if (o.id == id)
      return o;
  throw std::runtime_error("no object " + std::to_string(id));
}

TEST(SceneEvaluation, PerfectClustersAreFoundWithIoUOne)
{
  const auto& scene = fourObjects();
  ObservedFrame observed;
  observed.table_found = true;
  observed.table = scene.table_plane;
  for (int k = 1; k <= 4; ++k)
    observed.objects.push_back(clusterOf(scene, {k}));
  std::map<int, pcl_grasp::SceneObjectTruth> truth;
  truth[2] = {"bottle", false, false};
  truth[3] = {"plate", false, false};
  const auto frame = pcl_grasp::evaluateSceneFrame(*scene.cloud, mosdLabels(scene), observed, truth);
  ASSERT_EQ(frame.objects.size(), 4u);
  EXPECT_LT(frame.normal_error_deg, 1e-3);
  for (const auto& o : frame.objects) {
    EXPECT_EQ(o.outcome, "found") << o.id;
    EXPECT_NEAR(o.iou, 1.0, 1e-12) << o.id;
    EXPECT_EQ(o.predicted, "bottle");
  }
  EXPECT_TRUE(objectWithId(frame, 2).apart);
  EXPECT_TRUE(objectWithId(frame, 3).apart);
  EXPECT_FALSE(objectWithId(frame, 4).apart);
  EXPECT_EQ(objectWithId(frame, 4).touching, std::vector<int>{5});
  EXPECT_EQ(frame.unmatched_clusters, 0u);
  const auto summary = pcl_grasp::summarize({frame});
  EXPECT_EQ(summary.apart, 2u);
  EXPECT_EQ(summary.apart_found, 2u);
  EXPECT_EQ(summary.touching, 2u);
  EXPECT_EQ(summary.clean_found, 2u);
  EXPECT_EQ(summary.clean_correct, 1u);  // the "plate" was taken for a bottle
}

TEST(SceneEvaluation, MergedSplitAndMissedAreToldApart)
{
  const auto& scene = fourObjects();
  ObservedFrame observed;
  observed.table_found = true;
  observed.table = scene.table_plane;
  observed.objects.push_back(clusterOf(scene, {3, 4}));  // the touching boxes as one
  // Object 2 in three parts by pixel order; object 1 not at all.
  const ObservedObject can = clusterOf(scene, {2});
  const std::size_t third = can.indices.size() / 3;
  for (int k = 0; k < 3; ++k) {
    ObservedObject part;
    part.indices.assign(can.indices.begin() + k * third,
                        k == 2 ? can.indices.end() : can.indices.begin() + (k + 1) * third);
    observed.objects.push_back(part);
  }
  const auto frame = pcl_grasp::evaluateSceneFrame(*scene.cloud, mosdLabels(scene), observed, {});
  EXPECT_EQ(objectWithId(frame, 2).outcome, "missed");
  EXPECT_EQ(objectWithId(frame, 3).outcome, "split");
  const auto& a = objectWithId(frame, 4);
  const auto& b = objectWithId(frame, 5);
  // The larger box is most of the cluster (found, with the other); the smaller merged into it.
  EXPECT_EQ(a.outcome, "found");
  EXPECT_EQ(a.merged_with, std::vector<int>{5});
  EXPECT_EQ(b.outcome, "merged");
  EXPECT_EQ(b.merged_with, std::vector<int>{4});
  EXPECT_EQ(frame.clusters, 4u);
  EXPECT_EQ(frame.unmatched_clusters, 2u);  // the split's other parts
}

TEST(SceneEvaluation, GraspsAreCheckedAgainstTheLabelledScene)
{
  const auto& scene = fourObjects();
  ObservedFrame observed;
  observed.table_found = true;
  observed.table = scene.table_plane;
  observed.objects.push_back(clusterOf(scene, {1}));
  // A grasp of the first can from the side, at mid height, world frame -> camera frame; and the
  // same grasp 8 cm lower, through the table.
  pcl_grasp::Grasp grasp;
  grasp.frame = pcl_grasp::Grasp::makeFrame(Eigen::Vector3f::UnitY(), Eigen::Vector3f::UnitX());
  grasp.position = Eigen::Vector3f(-0.25f, -0.01f, 0.06f);
  grasp.width = 0.07f;
  const auto toCamera = [&](pcl_grasp::Grasp g) {
    g.position = scene.world_to_camera * g.position;
    g.frame = scene.world_to_camera.linear() * g.frame;
    return g;
  };
  observed.objects[0].has_grasp = true;
  observed.objects[0].grasp = toCamera(grasp);
  auto frame = pcl_grasp::evaluateSceneFrame(*scene.cloud, mosdLabels(scene), observed, {});
  EXPECT_TRUE(objectWithId(frame, 2).grasp_clear) << objectWithId(frame, 2).grasp_problem;
  grasp.position.z() = -0.02f;
  observed.objects[0].grasp = toCamera(grasp);
  frame = pcl_grasp::evaluateSceneFrame(*scene.cloud, mosdLabels(scene), observed, {});
  EXPECT_FALSE(objectWithId(frame, 2).grasp_clear);
  EXPECT_NE(objectWithId(frame, 2).grasp_problem.find("table plane"), std::string::npos);
}

TEST(SceneEvaluation, ReportsAndBadInput)
{
  const auto& scene = fourObjects();
  ObservedFrame observed;
  observed.table_found = true;
  observed.table = scene.table_plane;
  observed.objects.push_back(clusterOf(scene, {1}));
  auto frame = pcl_grasp::evaluateSceneFrame(*scene.cloud, mosdLabels(scene), observed, {});
  frame.file = "dir/frame.pcd";
  const std::string markdown = pcl_grasp::sceneEvaluationMarkdown({frame});
  EXPECT_NE(markdown.find("| frame.pcd | 2 |"), std::string::npos) << markdown;
  EXPECT_NE(markdown.find("apart: found with IoU >= 0.5 | 1 of 2"), std::string::npos) << markdown;
  const std::string json = pcl_grasp::frameEvaluationJson(frame);
  EXPECT_NE(json.find("\"outcome\":\"found\""), std::string::npos);
  EXPECT_EQ(json.find('\n'), std::string::npos);
  EXPECT_THROW(pcl_grasp::evaluateSceneFrame(*scene.cloud, {1, 2}, observed, {}),
               pcl_grasp::InputError);
  observed.objects[0].indices.push_back(static_cast<int>(scene.cloud->size()));
  EXPECT_THROW(pcl_grasp::evaluateSceneFrame(*scene.cloud, mosdLabels(scene), observed, {}),
               pcl_grasp::InputError);
}

}  // namespace
