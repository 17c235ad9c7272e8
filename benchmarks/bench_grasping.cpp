// Grasp estimation at 1k to 1M points: each estimator on the generated object it is meant for,
// the GraspPlanner (default plan) for each class, and GraspQuality::evaluate against meshes of a
// few sizes.
//
// Every timed loop alternates between two samples of the same size (seeds 7 and 8), as a stream of
// views would, so that no call can reuse what the call before it computed on the same points.
#include <pcl_grasp/filters/mesh_sampler.h>
#include <pcl_grasp/filters/upright_alignment.h>
#include <pcl_grasp/grasping/grasp_estimator.h>
#include <pcl_grasp/grasping/grasp_planner.h>
#include <pcl_grasp/grasping/grasp_quality.h>
#include <pcl_grasp/synthetic/household_objects.h>

#include <pcl/point_types.h>

#include "bench_support.h"

#include <benchmark/benchmark.h>

#include <array>
#include <exception>
#include <map>
#include <memory>
#include <string>
#include <tuple>

namespace
{
using pcl_grasp_bench::Cloud;

using pcl_grasp_bench::alignedObjects;

void
sizes(benchmark::internal::Benchmark* b)
{
  b->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond);
}

/** The Hough handle's sizes: to 100k as the others, and 1M apart, one call in one repetition (its
 * median is that call): it takes about 12 s. */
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

/** One estimator (registry name) on the upright object of range(0) points. */
void
BM_GraspEstimator(benchmark::State& state, const std::string& estimator_name,
                  const std::string& kind)
{
  const auto estimator = pcl_grasp::makeGraspEstimator(estimator_name);
  const auto inputs = alignedObjects(kind, state.range(0));
  std::array<pcl_grasp::GraspRequest, 2> requests;
  pcl_grasp::Grasp grasp;
  for (std::size_t i = 0; i < 2; ++i) {
    requests[i].cloud = inputs[i];
    requests[i].object_class = pcl_grasp::synthetic::objectClass(kind);
    try {
      grasp = estimator->estimate(requests[i]);
    }
    catch (const std::exception& e) {
      state.SkipWithError(e.what());
      return;
    }
  }
  std::size_t call = 0;
  for (auto _ : state) {
    grasp = estimator->estimate(requests[call++ % 2]);
    benchmark::DoNotOptimize(grasp.position.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.counters["feasible"] = grasp.feasible ? 1.0 : 0.0;
  state.counters["width_mm"] = 1000.0 * grasp.width;
}
BENCHMARK_CAPTURE(BM_GraspEstimator, bottle_side, "bottle_side", "bottle")->Apply(sizes);
BENCHMARK_CAPTURE(BM_GraspEstimator, plate_rim, "plate_rim", "plate")->Apply(sizes);
BENCHMARK_CAPTURE(BM_GraspEstimator, plate_rim_bowl, "plate_rim", "bowl")->Apply(sizes);
BENCHMARK_CAPTURE(BM_GraspEstimator, mug_handle, "mug_handle", "mug")->Apply(sizes);
BENCHMARK_CAPTURE(BM_GraspEstimator, hough_handle, "hough_handle", "mug")->Apply(sizesTo100k);
BENCHMARK_CAPTURE(BM_GraspEstimator, hough_handle, "hough_handle", "mug")->Apply(oneCallAt1M);

/** The default plan for the object's class (GraspPlan::defaults(): the first feasible strategy
 * wins, so this is the winner plus any fallback tried before it). */
void
BM_GraspPlanner(benchmark::State& state, const std::string& kind)
{
  pcl_grasp::GraspPlanner planner;
  const auto inputs = alignedObjects(kind, state.range(0));
  const std::string object_class = pcl_grasp::synthetic::objectClass(kind);
  pcl_grasp::Grasp grasp;
  try {
    for (const auto& input : inputs)
      grasp = planner.plan(input, object_class);
  }
  catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  std::size_t call = 0;
  for (auto _ : state) {
    grasp = planner.plan(inputs[call++ % 2], object_class);
    benchmark::DoNotOptimize(grasp.position.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetLabel(grasp.strategy);
  state.counters["feasible"] = grasp.feasible ? 1.0 : 0.0;
}
BENCHMARK_CAPTURE(BM_GraspPlanner, bottle, "bottle")->Apply(sizes);
BENCHMARK_CAPTURE(BM_GraspPlanner, plate, "plate")->Apply(sizes);
BENCHMARK_CAPTURE(BM_GraspPlanner, bowl, "bowl")->Apply(sizes);
BENCHMARK_CAPTURE(BM_GraspPlanner, mug, "mug")->Apply(sizes);

/** The generated mug or bottle tessellated into about n triangles (1k to 1M; the exact count is
 * the benchmark's "triangles" counter), in the default mug's or bottle's proportions of segments
 * around the axis to segments along the handle or shoulder. */
pcl_grasp::TriangleMesh
tessellatedObject(const std::string& kind, std::int64_t n)
{
  // Found by search for 1k, 10k, 100k, 1M triangles (within 4%).
  static const std::map<std::pair<std::string, std::int64_t>, int> steps = {
      {{"mug", 1000}, 11},    {{"mug", 10000}, 44},   {{"mug", 100000}, 152},
      {{"mug", 1000000}, 492}, {{"bottle", 1000}, 4},  {{"bottle", 10000}, 16},
      {{"bottle", 100000}, 54}, {{"bottle", 1000000}, 175}};
  const int k = steps.at({kind, n});
  if (kind == "mug") {
    pcl_grasp::synthetic::MugParameters p;
    p.segments = 6 * k;
    p.handle_arc_segments = 2 * k;
    p.handle_tube_segments = k;
    return pcl_grasp::synthetic::makeMug(p);
  }
  pcl_grasp::synthetic::BottleParameters p;
  p.segments = 8 * k;
  p.shoulder_segments = k;
  return pcl_grasp::synthetic::makeBottle(p);
}

/** GraspQuality::evaluate of the default plan's grasp (mug_handle on the mug, bottle_side on the
 * bottle, computed from a 5000-point sample and mapped back to the mesh's frame) against the mesh
 * of about range(0) triangles. setMesh (which builds the triangle tree) is not timed. */
void
BM_GraspQuality(benchmark::State& state, const std::string& kind)
{
  const pcl_grasp::TriangleMesh mesh = tessellatedObject(kind, state.range(0));
  pcl_grasp::MeshSampler sampler;
  sampler.setInputMesh(std::make_shared<const pcl_grasp::TriangleMesh>(mesh));
  sampler.setParameters({5000, 7});
  auto sampled = std::make_shared<Cloud>();
  sampler.sample(*sampled);
  pcl_grasp::UprightAlignment<pcl::PointXYZ> align;
  pcl_grasp::UprightAlignmentParameters p;
  p.normalize_yaw = true;
  align.setParameters(p);
  align.setInputCloud(sampled);
  auto aligned = std::make_shared<Cloud>();
  align.filter(*aligned);
  pcl_grasp::GraspQuality quality;
  pcl_grasp::Grasp grasp;
  pcl_grasp::GraspVerdict verdict;
  try {
    pcl_grasp::GraspPlanner planner;
    grasp = planner.plan(aligned, pcl_grasp::synthetic::objectClass(kind))
                .transformed(align.getTransform().inverse(Eigen::Isometry));
    quality.setMesh(mesh);
    verdict = quality.evaluate(grasp);
  }
  catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  for (auto _ : state) {
    verdict = quality.evaluate(grasp);
    benchmark::DoNotOptimize(verdict.checks.data());
  }
  state.SetItemsProcessed(state.iterations());
  std::string outcome = verdict.success ? " success" : " failed:";
  for (const auto& check : verdict.failedChecks())
    outcome += " " + check;
  state.SetLabel(grasp.strategy + outcome);
  state.counters["triangles"] = static_cast<double>(mesh.triangles.size());
}
BENCHMARK_CAPTURE(BM_GraspQuality, mug, "mug")->Apply(sizes);
BENCHMARK_CAPTURE(BM_GraspQuality, bottle, "bottle")->Apply(sizes);
}  // namespace

BENCHMARK_MAIN();
