// Shape features at 1k, 10k, 100k and 1M points: each feature class of the signature, the
// composite, and the peers a PCL user would pick instead (ESF, VFH with and without its normal
// estimation), all on the same clouds in the same run.
//
// Every timed loop alternates between two samples of the same size (seeds 7 and 8), each with its
// own estimator object, as a stream of views would: no call sees the input of the call before, so
// results kept between calls (CylinderHandleEstimation reuses another object's last result on the
// same points) cannot turn the loop into cache hits.
#include <pcl_grasp/features/axis_ratio_estimation.h>
#include <pcl_grasp/features/cylinder_handle_estimation.h>
#include <pcl_grasp/features/hough_handle_estimation.h>
#include <pcl_grasp/features/projected_circle_fit.h>
#include <pcl_grasp/features/projected_rectangle_fit.h>
#include <pcl_grasp/features/shape_signature_estimation.h>
#include <pcl_grasp/features/signature_estimator.h>
#include <pcl_grasp/features/taper_estimation.h>

#include <pcl/common/common.h>
#include <pcl/features/esf.h>
#include <pcl/features/normal_3d.h>
#include <pcl/features/vfh.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include "bench_support.h"

#include <benchmark/benchmark.h>

#include <array>
#include <map>
#include <utility>

namespace
{
using pcl_grasp_bench::Cloud;

/** The generated mug, as the features get it, alternating two samples (bench_support.h). */
std::array<Cloud::ConstPtr, 2>
alignedMugs(std::int64_t n)
{
  return pcl_grasp_bench::alignedObjects("mug", n);
}

/** The normals' search radius: 3% of the cloud's bounding-box diagonal (5 mm on the mug). */
double
normalRadius(const Cloud& cloud)
{
  pcl::PointXYZ min_pt, max_pt;
  pcl::getMinMax3D(cloud, min_pt, max_pt);
  return 0.03 * (max_pt.getVector3fMap() - min_pt.getVector3fMap()).norm();
}

void
sizes(benchmark::internal::Benchmark* b)
{
  b->Arg(1000)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
}

/** Also at 5k points, the size at which the issue quotes ESF (about 20 ms). */
void
sizesWith5k(benchmark::internal::Benchmark* b)
{
  b->Arg(1000)->Arg(5000)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
}

/** Up to 100k points: for the Hough handle, whose 1M run (about 12 s a call) is registered apart
 * with one call (oneCallAt1M), and for VFH, whose normal estimation at 1M (about 1.5 min a call:
 * its neighbours per point grow with the density) is left out. */
void
sizesTo100k(benchmark::internal::Benchmark* b)
{
  b->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
}

void
sizesWith5kTo100k(benchmark::internal::Benchmark* b)
{
  b->Arg(1000)->Arg(5000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
}

/** One call, one repetition at 1M points (its median is that call). */
void
oneCallAt1M(benchmark::internal::Benchmark* b)
{
  b->Arg(1000000)->Iterations(1)->Repetitions(1)->Unit(benchmark::kMillisecond);
}

/** Runs a global feature with its default parameters on the aligned mug of range(0) points. */
template <typename Feature>
void
runFeature(benchmark::State& state)
{
  const auto inputs = alignedMugs(state.range(0));
  std::array<Feature, 2> features;
  for (std::size_t i = 0; i < 2; ++i)
    features[i].setInputCloud(inputs[i]);
  typename Feature::PointCloudOut output;
  std::size_t call = 0;
  for (auto _ : state) {
    features[call++ % 2].compute(output);
    benchmark::DoNotOptimize(output.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void
BM_AxisRatioEstimation(benchmark::State& state)
{
  runFeature<pcl_grasp::AxisRatioEstimation<pcl::PointXYZ>>(state);
}
BENCHMARK(BM_AxisRatioEstimation)->Apply(sizes);

void
BM_TaperEstimation(benchmark::State& state)
{
  runFeature<pcl_grasp::TaperEstimation<pcl::PointXYZ>>(state);
}
BENCHMARK(BM_TaperEstimation)->Apply(sizes);

void
BM_ProjectedCircleFit(benchmark::State& state)
{
  runFeature<pcl_grasp::ProjectedCircleFit<pcl::PointXYZ>>(state);
}
BENCHMARK(BM_ProjectedCircleFit)->Apply(sizes);

void
BM_ProjectedRectangleFit(benchmark::State& state)
{
  runFeature<pcl_grasp::ProjectedRectangleFit<pcl::PointXYZ>>(state);
}
BENCHMARK(BM_ProjectedRectangleFit)->Apply(sizes);

void
BM_CylinderHandleEstimation(benchmark::State& state)
{
  runFeature<pcl_grasp::CylinderHandleEstimation<pcl::PointXYZ>>(state);
}
BENCHMARK(BM_CylinderHandleEstimation)->Apply(sizes);

void
BM_HoughHandleEstimation(benchmark::State& state)
{
  runFeature<pcl_grasp::HoughHandleEstimation<pcl::PointXYZ>>(state);
}
BENCHMARK(BM_HoughHandleEstimation)->Apply(sizesTo100k);
BENCHMARK(BM_HoughHandleEstimation)->Apply(oneCallAt1M);

/** The composite signature (all 14 values), with either handle feature. */
void
BM_ShapeSignatureEstimation(
    benchmark::State& state,
    pcl_grasp::ShapeSignatureEstimation<pcl::PointXYZ>::HandleMethod handle)
{
  const auto inputs = alignedMugs(state.range(0));
  std::array<pcl_grasp::ShapeSignatureEstimation<pcl::PointXYZ>, 2> signatures;
  pcl_grasp::ShapeSignatureEstimation<pcl::PointXYZ>::Parameters p;
  p.handle = handle;
  for (std::size_t i = 0; i < 2; ++i) {
    signatures[i].setParameters(p);
    signatures[i].setInputCloud(inputs[i]);
  }
  pcl::PointCloud<pcl_grasp::ShapeSignature14> output;
  std::size_t call = 0;
  for (auto _ : state) {
    signatures[call++ % 2].compute(output);
    benchmark::DoNotOptimize(output.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK_CAPTURE(BM_ShapeSignatureEstimation, cylinder,
                  pcl_grasp::ShapeSignatureEstimation<pcl::PointXYZ>::HandleMethod::cylinder)
    ->Apply(sizesWith5k);
BENCHMARK_CAPTURE(BM_ShapeSignatureEstimation, hough,
                  pcl_grasp::ShapeSignatureEstimation<pcl::PointXYZ>::HandleMethod::hough)
    ->Apply(sizesWith5kTo100k);
BENCHMARK_CAPTURE(BM_ShapeSignatureEstimation, hough,
                  pcl_grasp::ShapeSignatureEstimation<pcl::PointXYZ>::HandleMethod::hough)
    ->Apply(oneCallAt1M);

/** The composite as the pipeline calls it: the registry's "ours" (ShapeSignatureEstimator),
 * a plain std::vector<float> out. */
void
BM_ShapeSignatureEstimator(benchmark::State& state)
{
  const auto inputs = alignedMugs(state.range(0));
  const std::array<pcl_grasp::SignatureEstimator::Ptr, 2> estimators = {
      pcl_grasp::makeSignatureEstimator("ours"), pcl_grasp::makeSignatureEstimator("ours")};
  std::size_t call = 0;
  for (auto _ : state) {
    const std::size_t i = call++ % 2;
    auto row = estimators[i]->compute(*inputs[i]);
    benchmark::DoNotOptimize(row.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ShapeSignatureEstimator)->Apply(sizesWith5k);

/** PCL's ESF, defaults. It reseeds rand() from the clock in every compute(), so its values (not
 * its cost) vary from run to run. */
void
BM_PclEsf(benchmark::State& state)
{
  const auto inputs = alignedMugs(state.range(0));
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
BENCHMARK(BM_PclEsf)->Apply(sizesWith5k);

/** VFH as a PCL user runs it on a bare cloud: normal estimation (kd-tree, radius 3% of the
 * bounding-box diagonal) and VFH, both timed. */
void
BM_PclVfhWithNormals(benchmark::State& state)
{
  const auto inputs = alignedMugs(state.range(0));
  const double radius = normalRadius(*inputs[0]);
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
BENCHMARK(BM_PclVfhWithNormals)->Apply(sizesWith5kTo100k);

/** VFH alone, the normals computed outside the timed loop (its compute() still builds the kd-tree
 * pcl::Feature asks for). */
void
BM_PclVfh(benchmark::State& state)
{
  const auto inputs = alignedMugs(state.range(0));
  std::array<pcl::VFHEstimation<pcl::PointXYZ, pcl::Normal, pcl::VFHSignature308>, 2> vfh;
  for (std::size_t i = 0; i < 2; ++i) {
    auto tree = std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> normal_estimation;
    normal_estimation.setInputCloud(inputs[i]);
    normal_estimation.setSearchMethod(tree);
    normal_estimation.setRadiusSearch(normalRadius(*inputs[i]));
    auto normals = std::make_shared<pcl::PointCloud<pcl::Normal>>();
    normal_estimation.compute(*normals);
    vfh[i].setInputCloud(inputs[i]);
    vfh[i].setInputNormals(normals);
    vfh[i].setSearchMethod(tree);
  }
  pcl::PointCloud<pcl::VFHSignature308> output;
  std::size_t call = 0;
  for (auto _ : state) {
    vfh[call++ % 2].compute(output);
    benchmark::DoNotOptimize(output.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_PclVfh)->Apply(sizesWith5kTo100k);
}  // namespace

BENCHMARK_MAIN();
