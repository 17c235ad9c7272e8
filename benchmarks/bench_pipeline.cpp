// The whole Pipeline<pcl::PointXYZ>::run at 1k to 1M input points on the generated mug, bottle and
// bowl, and on the same clouds in the same run the peers a PCL user would call instead: ESF alone,
// and VFH with its normal estimation.
//
// Three configurations, all the shipped bundle (models/default) with its pipeline.yaml:
// - "shipped": pipeline.yaml as shipped (voxel grid 3 mm, voxel-neighbour outlier removal, upright
//   alignment, signature "ours", the bundle's classifier, the grasp plan);
// - "sor": the same with pcl::StatisticalOutlierRemoval (mean_k 20, 2 sd; the shipped outlier
//   stage until issue 18) in place of the voxel-neighbour one, on the same clouds;
// - "no_outliers": the same without an outlier stage.
//
// Names: BM_Pipeline/<config>/<object>/<points>, BM_PclEsf/<object>/<points>,
// BM_PclVfhWithNormals/<object>/<points>.
//
// Every timed loop alternates between two samples of the same size (seeds 7 and 8), as a stream of
// views would, so that no run can reuse what the run before it computed on the same points.
#include <pcl_grasp/features/vfh_signature_estimator.h>
#include <pcl_grasp/pipeline/pipeline.h>
#include <pcl_grasp/pipeline/pipeline_config.h>
#include <pcl_grasp/synthetic/household_objects.h>

#include <pcl/common/common.h>
#include <pcl/features/esf.h>
#include <pcl/point_types.h>

#include <yaml-cpp/yaml.h>

#include "bench_support.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <exception>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace
{
using pcl_grasp_bench::Cloud;

const std::vector<std::string> kObjects = {"mug", "bottle", "bowl"};
const std::vector<std::int64_t> kSizes = {1000, 10000, 100000, 1000000};
/** VFH's normal estimation with the radius VfhSignatureEstimator uses (10% of the diagonal) has
 * about n / 240 neighbours per point, so it grows as n^2: about 28 s per call at 100k points
 * here (about 45 min at 1M). It stops at this size. */
constexpr std::int64_t kMaxVfhSize = 10000;

using pcl_grasp_bench::sampledObjects;

const std::vector<std::string> kConfigs = {"shipped", "sor", "no_outliers"};

/** models/default/pipeline.yaml as shipped, or with its outlier stage replaced or left out (see
 * the top of this file). */
pcl_grasp::PipelineConfig
pipelineConfig(const std::string& name)
{
  pcl_grasp::PipelineConfig config = pcl_grasp::loadPipelineConfig(pcl_grasp::defaultConfigPath());
  if (name == "shipped")
    return config;
  auto& filters = config.filters;
  const auto outliers =
      std::find_if(filters.begin(), filters.end(), [](const pcl_grasp::FilterStageConfig& stage) {
        return stage.type == "voxel_neighbour_outlier_removal";
      });
  if (outliers == filters.end())
    throw std::runtime_error("pipeline.yaml has no voxel_neighbour_outlier_removal stage");
  if (name == "no_outliers") {
    filters.erase(outliers);
    return config;
  }
  outliers->type = outliers->name = "outlier_removal";
  outliers->parameters = YAML::Load("{mean_k: 20, stddev_multiplier: 2.0}");
  return config;
}

/** One Pipeline per configuration, built once (the bundle is loaded outside the timed loop). */
pcl_grasp::Pipeline<pcl::PointXYZ>&
pipeline(const std::string& config)
{
  static std::map<std::string, std::unique_ptr<pcl_grasp::Pipeline<pcl::PointXYZ>>> cache;
  auto& p = cache[config];
  if (!p)
    p = std::make_unique<pcl_grasp::Pipeline<pcl::PointXYZ>>(pipelineConfig(config));
  return *p;
}

void
BM_Pipeline(benchmark::State& state, const std::string& config, const std::string& kind)
{
  pcl_grasp::Pipeline<pcl::PointXYZ>* built = nullptr;
  try {
    built = &pipeline(config);
  }
  catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  auto& p = *built;
  const auto inputs = sampledObjects(kind, state.range(0));
  pcl_grasp::PipelineResult result;
  try {
    for (const auto& input : inputs)
      result = p.run(input);
  }
  catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  // The pipeline's own per-stage clock (wall time), averaged over the timed runs.
  std::map<std::string, double> stage_ms;
  std::size_t call = 0;
  for (auto _ : state) {
    result = p.run(inputs[call++ % 2]);
    benchmark::DoNotOptimize(result.grasp.position.data());
    for (const auto& [stage, ms] : result.timings_ms)
      stage_ms[stage] += ms;
  }
  for (const auto& [stage, ms] : stage_ms)
    state.counters[stage + "_ms"] = benchmark::Counter(ms, benchmark::Counter::kAvgIterations);
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.counters["filtered_points"] = static_cast<double>(result.filtered_points);
  state.counters["correct"] = result.label == pcl_grasp::synthetic::objectClass(kind) ? 1.0 : 0.0;
  state.counters["has_grasp"] = result.has_grasp ? 1.0 : 0.0;
  state.SetLabel(result.label + " " + (result.has_grasp ? result.grasp.strategy : "no grasp"));
}

/** PCL's ESF with its defaults on the raw input cloud. */
void
BM_PclEsf(benchmark::State& state, const std::string& kind)
{
  const auto inputs = sampledObjects(kind, state.range(0));
  std::array<pcl::ESFEstimation<pcl::PointXYZ, pcl::ESFSignature640>, 2> esf;
  for (std::size_t i = 0; i < 2; ++i)
    esf[i].setInputCloud(inputs[i]);
  pcl::PointCloud<pcl::ESFSignature640> output;
  std::size_t call = 0;
  for (auto _ : state) {
    esf[call++ % 2].compute(output);
    benchmark::DoNotOptimize(output.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

/** VFH as a PCL user runs it on a bare cloud, both timed: pcl::NormalEstimation (kd-tree, radius
 * VfhSignatureParameters::normal_radius_fraction of the bounding-box diagonal, as the "vfh"
 * signature) and pcl::VFHEstimation. */
void
BM_PclVfhWithNormals(benchmark::State& state, const std::string& kind)
{
  const auto inputs = sampledObjects(kind, state.range(0));
  pcl::PointXYZ min_pt, max_pt;
  pcl::getMinMax3D(*inputs[0], min_pt, max_pt);
  const double radius = pcl_grasp::VfhSignatureParameters{}.normal_radius_fraction *
                        (max_pt.getVector3fMap() - min_pt.getVector3fMap()).norm();
  pcl::PointCloud<pcl::VFHSignature308> output;
  std::size_t call = 0;
  for (auto _ : state) {
    const auto& input = inputs[call++ % 2];
    pcl_grasp_bench::computeVfhWithNormals(input, radius, output);
    benchmark::DoNotOptimize(output.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.counters["normal_radius_mm"] = 1000.0 * radius;
}

void
registerBenchmarks()
{
  for (const auto& kind : kObjects) {
    for (const auto& config : kConfigs) {
      auto* b = benchmark::RegisterBenchmark(
          ("BM_Pipeline/" + config + "/" + kind).c_str(),
          [config, kind](benchmark::State& state) { BM_Pipeline(state, config, kind); });
      for (const auto n : kSizes)
        b->Arg(n);
      b->Unit(benchmark::kMillisecond);
    }
    auto* esf = benchmark::RegisterBenchmark(
        ("BM_PclEsf/" + kind).c_str(),
        [kind](benchmark::State& state) { BM_PclEsf(state, kind); });
    for (const auto n : kSizes)
      esf->Arg(n);
    esf->Unit(benchmark::kMillisecond);
    auto* vfh = benchmark::RegisterBenchmark(
        ("BM_PclVfhWithNormals/" + kind).c_str(),
        [kind](benchmark::State& state) { BM_PclVfhWithNormals(state, kind); });
    for (const auto n : kSizes)
      if (n <= kMaxVfhSize)
        vfh->Arg(n);
    vfh->Unit(benchmark::kMillisecond);
  }
}
}  // namespace

int
main(int argc, char** argv)
{
  registerBenchmarks();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv))
    return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
