// The classifier stage, one row per call: OneVsRestSvm::predict of the shipped bundle
// (models/default) and of freshly trained linear and RBF models, its parts (FeatureScaling::apply,
// decideClass), and loading the bundle. The cost does not depend on the cloud's size (the row has
// the signature's values whatever the points), so these benchmarks take no size argument.
#include <pcl_grasp/classifiers/feature_scaling.h>
#include <pcl_grasp/classifiers/model_bundle.h>
#include <pcl_grasp/classifiers/one_vs_rest_svm.h>
#include <pcl_grasp/classifiers/prediction.h>
#include <pcl_grasp/features/signature_estimator.h>
#include <pcl_grasp/filters/mesh_sampler.h>
#include <pcl_grasp/filters/upright_alignment.h>
#include <pcl_grasp/pipeline/pipeline_config.h>
#include <pcl_grasp/synthetic/household_objects.h>

#include <pcl/point_types.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace
{
using Cloud = pcl::PointCloud<pcl::PointXYZ>;

const std::vector<std::string> kClasses = {"bottle", "plate", "mug"};

/** The shipped bundle, models/default (the folder of defaultConfigPath()). */
std::string
defaultBundleFolder()
{
  return std::filesystem::path(pcl_grasp::defaultConfigPath()).parent_path().string();
}

const pcl_grasp::ModelBundle&
defaultBundle()
{
  static const pcl_grasp::ModelBundle bundle = pcl_grasp::loadBundle(defaultBundleFolder());
  return bundle;
}

/** The shipped signature of a 5000-point sample of the generated mug, stood upright: a row the
 * shipped bundle sees in practice. */
const std::vector<float>&
mugRow()
{
  static const std::vector<float> row = [] {
    pcl_grasp::MeshSampler sampler;
    sampler.setInputMesh(std::make_shared<const pcl_grasp::TriangleMesh>(
        pcl_grasp::synthetic::makeObject("mug")));
    sampler.setParameters({5000, 7});
    auto sampled = std::make_shared<Cloud>();
    sampler.sample(*sampled);
    pcl_grasp::UprightAlignment<pcl::PointXYZ> align;
    pcl_grasp::UprightAlignmentParameters p;
    p.normalize_yaw = true;
    align.setParameters(p);
    align.setInputCloud(sampled);
    Cloud aligned;
    align.filter(aligned);
    // The signature the shipped bundle was trained on, as its pipeline.yaml names it.
    const auto config = pcl_grasp::loadPipelineConfig(pcl_grasp::defaultConfigPath());
    return pcl_grasp::makeSignatureEstimator(config.signature)->compute(aligned);
  }();
  return row;
}

/** 363 rows per class (1089 rows, as many as the shipped bundle was trained on) of 14 values in
 * [0, 1] (like the signature's), each class a Gaussian blob (sigma 0.2) about its own random
 * centre, overlapping enough that the SVMs keep many support vectors. Fixed seed. */
struct SyntheticRows
{
  std::vector<std::vector<float>> rows;
  std::vector<std::string> labels;
};

const SyntheticRows&
syntheticRows()
{
  static const SyntheticRows data = [] {
    SyntheticRows d;
    std::mt19937 engine(3);
    std::uniform_real_distribution<float> centre(0.2f, 0.8f);
    std::normal_distribution<float> noise(0.f, 0.2f);
    for (const auto& label : kClasses) {
      std::vector<float> c(14);
      for (auto& v : c)
        v = centre(engine);
      for (int i = 0; i < 363; ++i) {
        std::vector<float> row(14);
        for (std::size_t j = 0; j < row.size(); ++j)
          row[j] = std::min(1.f, std::max(0.f, c[j] + noise(engine)));
        d.rows.push_back(row);
        d.labels.push_back(label);
      }
    }
    return d;
  }();
  return data;
}

std::shared_ptr<const pcl_grasp::OneVsRestSvm>
trainedSvm(pcl_grasp::SvmParameters::Kernel kernel)
{
  pcl_grasp::SvmParameters parameters;
  parameters.kernel = kernel;
  auto svm = std::make_shared<pcl_grasp::OneVsRestSvm>();
  svm->train(syntheticRows().rows, syntheticRows().labels, kClasses, parameters);
  return svm;
}

void
BM_ModelBundlePredict(benchmark::State& state)
{
  const auto& svm = defaultBundle().svm;
  const auto& row = mugRow();
  for (auto _ : state) {
    auto prediction = svm.predict(row);
    benchmark::DoNotOptimize(prediction.margins.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(svm.predict(row).label);
}
BENCHMARK(BM_ModelBundlePredict)->Unit(benchmark::kMicrosecond);

/** A model trained here on the synthetic rows (training is not timed), predicting a row of the
 * same kind. */
void
BM_OneVsRestSvmPredict(benchmark::State& state, pcl_grasp::SvmParameters::Kernel kernel)
{
  const auto svm = trainedSvm(kernel);
  const auto& row = syntheticRows().rows[150];
  for (auto _ : state) {
    auto prediction = svm->predict(row);
    benchmark::DoNotOptimize(prediction.margins.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_OneVsRestSvmPredict, linear, pcl_grasp::SvmParameters::Kernel::linear)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_OneVsRestSvmPredict, rbf, pcl_grasp::SvmParameters::Kernel::rbf)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_OneVsRestSvmPredict, quadratic, pcl_grasp::SvmParameters::Kernel::quadratic)
    ->Unit(benchmark::kMicrosecond);

/** The scaling alone (predict includes it): the shipped bundle's. */
void
BM_FeatureScalingApply(benchmark::State& state)
{
  const auto& scaling = defaultBundle().svm.scaling();
  const auto& row = mugRow();
  for (auto _ : state) {
    auto scaled = scaling.apply(row);
    benchmark::DoNotOptimize(scaled.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FeatureScalingApply)->Unit(benchmark::kMicrosecond);

/** The decision rule alone (predict includes it), on the shipped bundle's margins for the mug. */
void
BM_DecideClass(benchmark::State& state)
{
  const auto margins = defaultBundle().svm.decisionValues(mugRow());
  for (auto _ : state) {
    auto prediction = pcl_grasp::decideClass(margins, kClasses, -0.5);
    benchmark::DoNotOptimize(prediction.label.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DecideClass)->Unit(benchmark::kMicrosecond);

/** Reading and validating the shipped bundle: paid once, when a Pipeline is built. */
void
BM_LoadBundle(benchmark::State& state)
{
  const std::string folder = defaultBundleFolder();
  for (auto _ : state) {
    auto bundle = pcl_grasp::loadBundle(folder);
    benchmark::DoNotOptimize(&bundle);
  }
}
BENCHMARK(BM_LoadBundle)->Unit(benchmark::kMillisecond);
}  // namespace

BENCHMARK_MAIN();
