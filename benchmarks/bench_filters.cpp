// Filter stages at 1k to 1M points: mesh sampling, virtual scanning, voxel grid, the outlier
// removals (PCL's statistical one and our voxel-neighbour one, also both on the same voxelised
// clouds, as the pipeline runs them) and the alignments.
#include <pcl_grasp/filters/filter_stages.h>
#include <pcl_grasp/filters/hidden_point_removal.h>
#include <pcl_grasp/filters/hidden_point_removal_scanner.h>
#include <pcl_grasp/filters/mesh_sampler.h>
#include <pcl_grasp/filters/principal_axes_alignment.h>
#include <pcl_grasp/filters/upright_alignment.h>
#include <pcl_grasp/filters/virtual_scanner.h>
#include <pcl_grasp/synthetic/household_objects.h>
#include <pcl_grasp/synthetic/primitives.h>

#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_types.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>

namespace
{
using Cloud = pcl::PointCloud<pcl::PointXYZ>;

const pcl_grasp::TriangleMesh::ConstPtr&
mugMesh()
{
  static const auto mesh =
      std::make_shared<const pcl_grasp::TriangleMesh>(pcl_grasp::synthetic::makeObject("mug"));
  return mesh;
}

/** A surface sample of the generated mug with n points (cached: setup is not timed). */
const Cloud::ConstPtr&
mugCloud(std::int64_t n)
{
  static std::map<std::int64_t, Cloud::ConstPtr> cache;
  auto& cloud = cache[n];
  if (!cloud) {
    pcl_grasp::MeshSampler sampler;
    sampler.setInputMesh(mugMesh());
    sampler.setParameters({static_cast<std::size_t>(n), 7});
    auto sampled = std::make_shared<Cloud>();
    sampler.sample(*sampled);
    cloud = sampled;
  }
  return cloud;
}

void
sizes(benchmark::internal::Benchmark* b)
{
  b->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond);
}

/** The outlier removals' sizes: to 100k as the others, and 1M apart, one call in one repetition
 * (its median is that call): it takes about 9 s, long enough to be steady. */
void
sizesTo100k(benchmark::internal::Benchmark* b)
{
  b->RangeMultiplier(10)->Range(1000, 100000)->Unit(benchmark::kMillisecond);
}

void
oneCallAt1M(benchmark::internal::Benchmark* b)
{
  b->Arg(1000000)->Iterations(1)->Repetitions(1)->Unit(benchmark::kMillisecond);
}

void
BM_MeshSampler(benchmark::State& state)
{
  pcl_grasp::MeshSampler sampler;
  sampler.setInputMesh(mugMesh());
  sampler.setParameters({static_cast<std::size_t>(state.range(0)), 1});
  Cloud cloud;
  for (auto _ : state) {
    sampler.sample(cloud);
    benchmark::DoNotOptimize(cloud.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_MeshSampler)->Apply(sizes);

/** A 640 x 480 view of a sphere tessellated into about range(0) triangles. */
void
BM_VirtualScanner(benchmark::State& state)
{
  const int rings = std::max(2, static_cast<int>(std::sqrt(state.range(0) / 4.0)));
  pcl_grasp::VirtualScanner scanner;
  scanner.setInputMesh(std::make_shared<const pcl_grasp::TriangleMesh>(
      pcl_grasp::synthetic::makeSphere(0.05f, 2 * rings, rings + 1)));
  pcl_grasp::VirtualScanner::Parameters p;
  pcl_grasp::VirtualScanner::lookAtSpherical(p, {0.f, 0.f, 0.05f}, 0.3f, 0.5f, 0.8f);
  p.add_noise = true;
  scanner.setParameters(p);
  Cloud cloud;
  for (auto _ : state) {
    scanner.scan(cloud);
    benchmark::DoNotOptimize(cloud.data());
  }
  state.counters["triangles"] = static_cast<double>(scanner.getInputMesh()->triangles.size());
  state.counters["points"] = static_cast<double>(cloud.size());
}
BENCHMARK(BM_VirtualScanner)->Apply(sizes);

/** HiddenPointRemoval alone on a range(0)-point sample of the mug, seen from 0.9 m. */
void
BM_HiddenPointRemoval(benchmark::State& state)
{
  pcl_grasp::HiddenPointRemoval<pcl::PointXYZ> hpr;
  hpr.setParameters({Eigen::Vector3f(0.5f, -0.6f, 0.45f), 100.0});
  hpr.setInputCloud(mugCloud(state.range(0)));
  pcl::Indices visible;
  for (auto _ : state) {
    hpr.filter(visible);
    benchmark::DoNotOptimize(visible.data());
  }
  state.counters["visible"] = static_cast<double>(visible.size());
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_HiddenPointRemoval)
    ->RangeMultiplier(10)
    ->Range(1000, 100000)
    ->Unit(benchmark::kMillisecond);

/** One partial view as makeViews' hpr renderer makes it (sample, HPR, noise) of the mug with a
 * range(0)-point dense sample; 20000 is the protocol's default. */
void
BM_HiddenPointRemovalScanner(benchmark::State& state)
{
  pcl_grasp::VirtualScanner::Parameters camera;
  pcl_grasp::VirtualScanner::lookAtSpherical(camera, {0.f, 0.f, 0.05f}, 0.3f, 0.5f, 0.9f);
  pcl_grasp::HiddenPointRemovalScanner scanner;
  pcl_grasp::HiddenPointRemovalScanner::Parameters p;
  p.eye = camera.eye;
  p.target = camera.target;
  p.up = camera.up;
  p.sample_points = static_cast<std::size_t>(state.range(0));
  p.noise.lateral_sigma_px = 0.5f;
  p.noise.disparity_step_px = 0.125f;
  scanner.setInputMesh(mugMesh());
  scanner.setParameters(p);
  Cloud cloud;
  for (auto _ : state) {
    scanner.scan(cloud);
    benchmark::DoNotOptimize(cloud.data());
  }
  state.counters["points"] = static_cast<double>(cloud.size());
}
BENCHMARK(BM_HiddenPointRemovalScanner)
    ->Arg(5000)
    ->Arg(20000)
    ->Arg(50000)
    ->Unit(benchmark::kMillisecond);

void
runStage(benchmark::State& state, const pcl_grasp::FilterStage<pcl::PointXYZ>::Ptr& stage)
{
  const auto& input = mugCloud(state.range(0));
  Cloud output;
  for (auto _ : state) {
    stage->apply(input, output);
    benchmark::DoNotOptimize(output.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.counters["out_points"] = static_cast<double>(output.size());
}

void
BM_VoxelGrid(benchmark::State& state)
{
  runStage(state, pcl_grasp::makeVoxelGridStage<pcl::PointXYZ>({0.003f, 1}));
}
BENCHMARK(BM_VoxelGrid)->Apply(sizes);

/** PCL's own filter called directly: the stage's overhead (the finite-point pass, checks) is the
 * difference. */
template <typename PclFilter>
void
runPclFilter(benchmark::State& state, PclFilter& filter)
{
  filter.setInputCloud(mugCloud(state.range(0)));
  Cloud output;
  for (auto _ : state) {
    filter.filter(output);
    benchmark::DoNotOptimize(output.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.counters["out_points"] = static_cast<double>(output.size());
}

void
BM_PclVoxelGrid(benchmark::State& state)
{
  pcl::VoxelGrid<pcl::PointXYZ> filter;
  filter.setLeafSize(0.003f, 0.003f, 0.003f);
  runPclFilter(state, filter);
}
BENCHMARK(BM_PclVoxelGrid)->Apply(sizes);

void
BM_PclOutlierRemoval(benchmark::State& state)
{
  pcl::StatisticalOutlierRemoval<pcl::PointXYZ> filter;
  filter.setMeanK(20);
  filter.setStddevMulThresh(2.0);
  runPclFilter(state, filter);
}
BENCHMARK(BM_PclOutlierRemoval)->Apply(sizesTo100k);
BENCHMARK(BM_PclOutlierRemoval)->Apply(oneCallAt1M);

void
BM_OutlierRemoval(benchmark::State& state)
{
  runStage(state, pcl_grasp::makeOutlierRemovalStage<pcl::PointXYZ>({20, 2.0}));
}
BENCHMARK(BM_OutlierRemoval)->Apply(sizesTo100k);
BENCHMARK(BM_OutlierRemoval)->Apply(oneCallAt1M);

void
BM_VoxelNeighbourOutlierRemoval(benchmark::State& state)
{
  runStage(state, pcl_grasp::makeVoxelNeighbourOutlierRemovalStage<pcl::PointXYZ>({0.003f, 5}));
}
BENCHMARK(BM_VoxelNeighbourOutlierRemoval)->Apply(sizes);

/** The mug sample after the pipeline's 3 mm voxel grid (cached): what an outlier stage after it
 * sees. */
const Cloud::ConstPtr&
voxelisedMugCloud(std::int64_t n)
{
  static std::map<std::int64_t, Cloud::ConstPtr> cache;
  auto& cloud = cache[n];
  if (!cloud) {
    auto voxelised = std::make_shared<Cloud>();
    pcl_grasp::makeVoxelGridStage<pcl::PointXYZ>({0.003f, 1})->apply(mugCloud(n), *voxelised);
    cloud = voxelised;
  }
  return cloud;
}

/** Both outlier stages on the same voxelised clouds (items: the input points before the voxel
 * grid, as in the pipeline's benchmark). */
void
runAfterVoxelGrid(benchmark::State& state, const pcl_grasp::FilterStage<pcl::PointXYZ>::Ptr& stage)
{
  const auto& input = voxelisedMugCloud(state.range(0));
  Cloud output;
  for (auto _ : state) {
    stage->apply(input, output);
    benchmark::DoNotOptimize(output.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.counters["in_points"] = static_cast<double>(input->size());
  state.counters["out_points"] = static_cast<double>(output.size());
}

void
BM_AfterVoxelGrid_OutlierRemoval(benchmark::State& state)
{
  runAfterVoxelGrid(state, pcl_grasp::makeOutlierRemovalStage<pcl::PointXYZ>({20, 2.0}));
}
BENCHMARK(BM_AfterVoxelGrid_OutlierRemoval)->Apply(sizesTo100k);

void
BM_AfterVoxelGrid_VoxelNeighbourOutlierRemoval(benchmark::State& state)
{
  runAfterVoxelGrid(
      state, pcl_grasp::makeVoxelNeighbourOutlierRemovalStage<pcl::PointXYZ>({0.003f, 5}));
}
BENCHMARK(BM_AfterVoxelGrid_VoxelNeighbourOutlierRemoval)->Apply(sizes);

void
BM_CropBox(benchmark::State& state)
{
  pcl_grasp::CropBoxParameters p;
  p.min_m = Eigen::Vector3f(-0.2f, -0.2f, 0.01f);
  p.max_m = Eigen::Vector3f(0.2f, 0.2f, 0.5f);
  runStage(state, pcl_grasp::makeCropBoxStage<pcl::PointXYZ>(p));
}
BENCHMARK(BM_CropBox)->Apply(sizes);

void
BM_UprightAlignment(benchmark::State& state)
{
  pcl_grasp::UprightAlignmentParameters p;
  p.normalize_yaw = true;
  runStage(state, pcl_grasp::makeUprightAlignmentStage<pcl::PointXYZ>(p));
}
BENCHMARK(BM_UprightAlignment)->Apply(sizes);

void
BM_PrincipalAxesAlignment(benchmark::State& state)
{
  runStage(state, pcl_grasp::makePrincipalAxesAlignmentStage<pcl::PointXYZ>());
}
BENCHMARK(BM_PrincipalAxesAlignment)->Apply(sizes);
}  // namespace

BENCHMARK_MAIN();
