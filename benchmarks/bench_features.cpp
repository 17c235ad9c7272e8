// Shape features at 1k, 10k and 100k points: each feature class of the signature, the composite,
// and the peers a PCL user would pick instead (ESF, VFH with and without its normal estimation),
// all on the same clouds in the same run.
#include <pcl_grasp/features/axis_ratio_estimation.h>
#include <pcl_grasp/features/cylinder_handle_estimation.h>
#include <pcl_grasp/features/hough_handle_estimation.h>
#include <pcl_grasp/features/projected_circle_fit.h>
#include <pcl_grasp/features/projected_rectangle_fit.h>
#include <pcl_grasp/features/shape_signature_estimation.h>
#include <pcl_grasp/features/taper_estimation.h>
#include <pcl_grasp/filters/mesh_sampler.h>
#include <pcl_grasp/filters/upright_alignment.h>
#include <pcl_grasp/synthetic/household_objects.h>

#include <pcl/common/common.h>
#include <pcl/features/esf.h>
#include <pcl/features/normal_3d.h>
#include <pcl/features/vfh.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include <benchmark/benchmark.h>

#include <map>

namespace
{
using Cloud = pcl::PointCloud<pcl::PointXYZ>;

/** A surface sample of the generated mug with n points, stood upright with its yaw normalised, as
 * the features expect it (cached: setup is not timed). */
const Cloud::ConstPtr&
alignedMug(std::int64_t n)
{
  static const auto mesh =
      std::make_shared<const pcl_grasp::TriangleMesh>(pcl_grasp::synthetic::makeObject("mug"));
  static std::map<std::int64_t, Cloud::ConstPtr> cache;
  auto& cloud = cache[n];
  if (!cloud) {
    pcl_grasp::MeshSampler sampler;
    sampler.setInputMesh(mesh);
    sampler.setParameters({static_cast<std::size_t>(n), 7});
    auto sampled = std::make_shared<Cloud>();
    sampler.sample(*sampled);
    pcl_grasp::UprightAlignment<pcl::PointXYZ> align;
    pcl_grasp::UprightAlignmentParameters p;
    p.normalize_yaw = true;
    align.setParameters(p);
    align.setInputCloud(sampled);
    auto aligned = std::make_shared<Cloud>();
    align.filter(*aligned);
    cloud = aligned;
  }
  return cloud;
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
  b->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
}

/** Also at 5k points, the size at which the issue quotes ESF (about 20 ms). */
void
sizesWith5k(benchmark::internal::Benchmark* b)
{
  b->Arg(1000)->Arg(5000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
}

/** Runs a global feature with its default parameters on the aligned mug of range(0) points. */
template <typename Feature>
void
runFeature(benchmark::State& state)
{
  Feature feature;
  feature.setInputCloud(alignedMug(state.range(0)));
  typename Feature::PointCloudOut output;
  for (auto _ : state) {
    feature.compute(output);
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
BENCHMARK(BM_HoughHandleEstimation)->Apply(sizes);

/** The composite signature (all 14 values), with either handle feature. */
void
BM_ShapeSignatureEstimation(
    benchmark::State& state,
    pcl_grasp::ShapeSignatureEstimation<pcl::PointXYZ>::HandleMethod handle)
{
  pcl_grasp::ShapeSignatureEstimation<pcl::PointXYZ> signature;
  pcl_grasp::ShapeSignatureEstimation<pcl::PointXYZ>::Parameters p;
  p.handle = handle;
  signature.setParameters(p);
  signature.setInputCloud(alignedMug(state.range(0)));
  pcl::PointCloud<pcl_grasp::ShapeSignature14> output;
  for (auto _ : state) {
    signature.compute(output);
    benchmark::DoNotOptimize(output.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK_CAPTURE(BM_ShapeSignatureEstimation, cylinder,
                  pcl_grasp::ShapeSignatureEstimation<pcl::PointXYZ>::HandleMethod::cylinder)
    ->Apply(sizesWith5k);
BENCHMARK_CAPTURE(BM_ShapeSignatureEstimation, hough,
                  pcl_grasp::ShapeSignatureEstimation<pcl::PointXYZ>::HandleMethod::hough)
    ->Apply(sizesWith5k);

/** PCL's ESF, defaults. It reseeds rand() from the clock in every compute(), so its values (not
 * its cost) vary from run to run. */
void
BM_PclEsf(benchmark::State& state)
{
  pcl::ESFEstimation<pcl::PointXYZ, pcl::ESFSignature640> esf;
  esf.setInputCloud(alignedMug(state.range(0)));
  pcl::PointCloud<pcl::ESFSignature640> output;
  for (auto _ : state) {
    esf.compute(output);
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
  const auto& input = alignedMug(state.range(0));
  const double radius = normalRadius(*input);
  pcl::PointCloud<pcl::VFHSignature308> output;
  for (auto _ : state) {
    auto tree = std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> normal_estimation;
    normal_estimation.setInputCloud(input);
    normal_estimation.setSearchMethod(tree);
    normal_estimation.setRadiusSearch(radius);
    auto normals = std::make_shared<pcl::PointCloud<pcl::Normal>>();
    normal_estimation.compute(*normals);
    pcl::VFHEstimation<pcl::PointXYZ, pcl::Normal, pcl::VFHSignature308> vfh;
    vfh.setInputCloud(input);
    vfh.setInputNormals(normals);
    vfh.setSearchMethod(tree);
    vfh.compute(output);
    benchmark::DoNotOptimize(output.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.counters["normal_radius_mm"] = 1000.0 * radius;
}
BENCHMARK(BM_PclVfhWithNormals)->Apply(sizesWith5k);

/** VFH alone, the normals computed outside the timed loop (its compute() still builds the kd-tree
 * pcl::Feature asks for). */
void
BM_PclVfh(benchmark::State& state)
{
  const auto& input = alignedMug(state.range(0));
  auto tree = std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> normal_estimation;
  normal_estimation.setInputCloud(input);
  normal_estimation.setSearchMethod(tree);
  normal_estimation.setRadiusSearch(normalRadius(*input));
  auto normals = std::make_shared<pcl::PointCloud<pcl::Normal>>();
  normal_estimation.compute(*normals);
  pcl::VFHEstimation<pcl::PointXYZ, pcl::Normal, pcl::VFHSignature308> vfh;
  vfh.setInputCloud(input);
  vfh.setInputNormals(normals);
  vfh.setSearchMethod(tree);
  pcl::PointCloud<pcl::VFHSignature308> output;
  for (auto _ : state) {
    vfh.compute(output);
    benchmark::DoNotOptimize(output.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_PclVfh)->Apply(sizesWith5k);
}  // namespace

BENCHMARK_MAIN();
