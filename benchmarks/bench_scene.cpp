// Whole depth-camera frames: ScenePipeline<pcl::PointXYZRGBA>::run with the shipped configuration
// (models/default/pipeline.yaml and its scene: section) on the 12 real Kinect frames of
// $DATASET_DIR/scenes (default: ../shared/datasets next to the source tree), each of its stages
// alone, and the chain PCL's tutorials give for the same job run on the same frames.
//
// Names (per frame, e.g. learn_learn33):
// - BM_ScenePipeline/<frame>: the whole frame: table, objects, obstacles, and every object's
//   classification and grasp (counters: each stage's mean ms by the pipeline's own clock, the
//   objects found);
// - BM_TablePlane/<frame>: TablePlaneSegmentation alone;
// - BM_TabletopObjects/<frame>: TabletopObjectExtraction alone (the table given);
// - BM_Segmentation/<frame>: the two, as the peer does the same work;
// - BM_PclTutorialChain/<frame>: pcl::SACSegmentation (RANSAC plane, 2 cm, on the finite points)
//   + pcl::ConvexHull of its inliers + pcl::ExtractPolygonalPrismData (1 to 50 cm) +
//   pcl::EuclideanClusterExtraction with a k-d tree at the same cluster tolerance (3.5 cm) and
//   the same minimum size (500 points);
// - BM_ScenePipeline/synthetic8: a generated 640 x 480 frame of 8 objects (VirtualScanner with
//   Kinect noise), the "up to 8 objects" case.
// Without the dataset, the real frames are skipped with a message (the synthetic one still runs).
#include <pcl_grasp/io/scene_loader.h>
#include <pcl_grasp/pipeline/pipeline_config.h>
#include <pcl_grasp/pipeline/scene_config.h>
#include <pcl_grasp/pipeline/scene_pipeline.h>
#include <pcl_grasp/synthetic/household_objects.h>

#include "../test/support/synthetic_scene.h"

#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/extract_polygonal_prism_data.h>
#include <pcl/segmentation/sac_segmentation.h>
#include <pcl/surface/convex_hull.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace
{
namespace fs = std::filesystem;
using Cloud = pcl::PointCloud<pcl::PointXYZRGBA>;
using ScenePipeline = pcl_grasp::ScenePipeline<pcl::PointXYZRGBA>;

fs::path
scenesDir()
{
  const char* dataset = std::getenv("DATASET_DIR");
  return fs::path(dataset && *dataset ? dataset : PCL_GRASP_SOURCE_DIR "/../shared/datasets") /
         "scenes";
}

ScenePipeline&
scenePipeline()
{
  static ScenePipeline pipeline(pcl_grasp::loadPipelineConfig(pcl_grasp::defaultConfigPath()));
  return pipeline;
}

void
BM_ScenePipeline(benchmark::State& state, Cloud::ConstPtr cloud)
{
  ScenePipeline& pipeline = scenePipeline();
  pcl_grasp::SceneResult result = pipeline.run(cloud);  // warm: pages, first-call costs
  std::map<std::string, double> stages;
  for (auto _ : state) {
    result = pipeline.run(cloud);
    for (const auto& [stage, ms] : result.timings_ms)
      stages[stage] += ms;
    benchmark::DoNotOptimize(result.objects.data());
  }
  for (const auto& [stage, ms] : stages)
    state.counters[stage + "_ms"] = benchmark::Counter(ms, benchmark::Counter::kAvgIterations);
  state.counters["objects"] = static_cast<double>(result.objects.size());
}

void
BM_TablePlane(benchmark::State& state, Cloud::ConstPtr cloud)
{
  pcl_grasp::TablePlaneSegmentation<pcl::PointXYZRGBA> segmentation;
  segmentation.setParameters(scenePipeline().getSceneConfig().table);
  segmentation.setInputCloud(cloud);
  pcl_grasp::TablePlane table;
  for (auto _ : state) {
    segmentation.segment(table);
    benchmark::DoNotOptimize(table.inliers.data());
  }
  state.counters["inliers"] = static_cast<double>(table.inliers.size());
}

void
BM_TabletopObjects(benchmark::State& state, Cloud::ConstPtr cloud)
{
  pcl_grasp::TablePlaneSegmentation<pcl::PointXYZRGBA> segmentation;
  segmentation.setParameters(scenePipeline().getSceneConfig().table);
  segmentation.setInputCloud(cloud);
  pcl_grasp::TablePlane table;
  segmentation.segment(table);
  pcl_grasp::TabletopObjectExtraction<pcl::PointXYZRGBA> extraction;
  extraction.setParameters(scenePipeline().getSceneConfig().objects);
  extraction.setInputCloud(cloud);
  std::vector<pcl_grasp::TabletopObject> objects;
  for (auto _ : state) {
    extraction.setTable(table);
    extraction.segment(objects);
    benchmark::DoNotOptimize(objects.data());
  }
  state.counters["objects"] = static_cast<double>(objects.size());
}

void
BM_Segmentation(benchmark::State& state, Cloud::ConstPtr cloud)
{
  pcl_grasp::TablePlaneSegmentation<pcl::PointXYZRGBA> segmentation;
  segmentation.setParameters(scenePipeline().getSceneConfig().table);
  pcl_grasp::TabletopObjectExtraction<pcl::PointXYZRGBA> extraction;
  extraction.setParameters(scenePipeline().getSceneConfig().objects);
  pcl_grasp::TablePlane table;
  std::vector<pcl_grasp::TabletopObject> objects;
  for (auto _ : state) {
    segmentation.setInputCloud(cloud);
    segmentation.segment(table);
    if (table.found) {
      extraction.setInputCloud(cloud);
      extraction.setTable(table);
      extraction.segment(objects);
    }
    benchmark::DoNotOptimize(objects.data());
  }
  state.counters["objects"] = static_cast<double>(objects.size());
}

/** The tutorials' chain (planar segmentation, polygonal prism, Euclidean clustering). */
std::size_t
pclTutorialChain(const Cloud::ConstPtr& cloud, float tolerance, std::size_t min_points)
{
  auto finite = std::make_shared<pcl::Indices>();
  for (std::size_t i = 0; i < cloud->size(); ++i)
    if ((*cloud)[i].getVector3fMap().allFinite())
      finite->push_back(static_cast<pcl::index_t>(i));
  pcl::SACSegmentation<pcl::PointXYZRGBA> sac;
  sac.setOptimizeCoefficients(true);
  sac.setModelType(pcl::SACMODEL_PLANE);
  sac.setMethodType(pcl::SAC_RANSAC);
  sac.setMaxIterations(200);
  sac.setDistanceThreshold(0.02);
  sac.setInputCloud(cloud);
  sac.setIndices(finite);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coefficients;
  sac.segment(inliers, coefficients);
  if (inliers.indices.size() < 3)
    return 0;
  auto table = std::make_shared<Cloud>();
  for (const auto i : inliers.indices)
    table->push_back((*cloud)[i]);
  pcl::ConvexHull<pcl::PointXYZRGBA> hull;
  hull.setDimension(2);
  hull.setInputCloud(table);
  auto polygon = std::make_shared<Cloud>();
  hull.reconstruct(*polygon);
  pcl::ExtractPolygonalPrismData<pcl::PointXYZRGBA> prism;
  prism.setInputCloud(cloud);
  prism.setIndices(finite);
  prism.setInputPlanarHull(polygon);
  prism.setHeightLimits(0.01, 0.5);
  auto above = std::make_shared<pcl::PointIndices>();
  prism.segment(*above);
  pcl::EuclideanClusterExtraction<pcl::PointXYZRGBA> clustering;
  clustering.setInputCloud(cloud);
  clustering.setIndices(above);
  clustering.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointXYZRGBA>>());
  clustering.setClusterTolerance(tolerance);
  clustering.setMinClusterSize(static_cast<pcl::uindex_t>(min_points));
  std::vector<pcl::PointIndices> clusters;
  clustering.extract(clusters);
  return clusters.size();
}

void
BM_PclTutorialChain(benchmark::State& state, Cloud::ConstPtr cloud)
{
  const auto& objects = scenePipeline().getSceneConfig().objects;
  std::size_t clusters = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(
        clusters = pclTutorialChain(cloud, objects.cluster_tolerance_m, objects.min_cluster_points));
  state.counters["objects"] = static_cast<double>(clusters);
}

/** 8 generated objects standing apart, 640 x 480 with Kinect noise, in the camera's frame. */
Cloud::ConstPtr
syntheticFrame()
{
  std::vector<pcl_grasp_test::SceneObject> objects;
  const char* kinds[] = {"bottle", "mug", "bowl", "can", "glass", "cup", "box", "bottle"};
  for (int k = 0; k < 8; ++k)
    objects.push_back({pcl_grasp::synthetic::makeObject(kinds[k]),
                       {-0.3f + 0.2f * (k % 4), -0.1f + 0.22f * (k / 4)},
                       0.4f * k});
  pcl_grasp_test::SceneCamera camera;
  camera.intrinsics = {640, 480, 525.f, 525.f, 319.5f, 239.5f};
  camera.eye = Eigen::Vector3f(0.f, -0.8f, 0.75f);
  camera.target = Eigen::Vector3f(0.f, 0.05f, 0.f);
  camera.add_noise = true;
  return pcl_grasp_test::makeSyntheticScene(objects, camera).cloud;
}
}  // namespace

int
main(int argc, char** argv)
{
  std::vector<std::pair<std::string, Cloud::ConstPtr>> frames;
  const fs::path dir = scenesDir();
  std::error_code error;
  if (fs::is_directory(dir, error)) {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir, error))
      if (entry.path().extension() == ".pcd")
        files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    for (const auto& file : files)
      frames.emplace_back(file.stem().string(), pcl_grasp::io::loadScene(file.string()));
  }
  if (frames.empty())
    std::cerr << "bench_scene: no frames in " << dir.string()
              << " (set DATASET_DIR to the datasets folder); the real frames are skipped\n";
  for (const auto& [name, cloud] : frames) {
    benchmark::RegisterBenchmark(("BM_ScenePipeline/" + name).c_str(), BM_ScenePipeline, cloud)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_TablePlane/" + name).c_str(), BM_TablePlane, cloud)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_TabletopObjects/" + name).c_str(), BM_TabletopObjects,
                                 cloud)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_Segmentation/" + name).c_str(), BM_Segmentation, cloud)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_PclTutorialChain/" + name).c_str(), BM_PclTutorialChain,
                                 cloud)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(3);
  }
  benchmark::RegisterBenchmark("BM_ScenePipeline/synthetic8", BM_ScenePipeline, syntheticFrame())
      ->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
