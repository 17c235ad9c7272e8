// The Python binding's overhead: pcl_grasp.Pipeline.classify called through the interpreter
// against the C++ Pipeline<pcl::PointXYZ>::run on the same clouds, with the same configuration
// file, in one process (Python is embedded; the module is imported from the build tree).
//
// Two configurations, as in bench_pipeline: "shipped" is models/default/pipeline.yaml,
// "no_outliers" the same without its outlier stage (written to a file at start: voxel grid 3 mm,
// upright alignment with yaw, the shipped signature and bundle, the default grasp plan).
//
// - BM_CppPipelineRun/<config>/<object>/<points>: pipeline.run(cloud);
// - BM_PythonClassify/<config>/<object>/<points>: pipeline.classify(points) of a
//   pcl_grasp.Pipeline(config) on the same clouds as float64 (N, 3) C-order arrays (what
//   np.asarray(pcd.points) gives an Open3D user), then result.label and result.grasp.position
//   read as a caller would;
// - BM_BindingOverhead/<config>/<object>/<points>: both in one loop, each call timed on the
//   thread's CPU clock (everything runs on the calling thread; another process taking the core
//   does not count). An iteration is four calls, C++ run, Python classify, Python classify, C++
//   run, on the two samples by turns, so that every call follows a call on the other sample, and
//   each kind of call follows each kind once. (Paired calls on the same cloud do not work: the
//   second runs on caches the first warmed, ~30% faster at 10k points, whichever of the two it
//   is.) Counters cpp_us and python_us: per sample, the median of that kind of call's times,
//   averaged over the two samples; overhead_us = python_us - cpp_us, what the binding adds to
//   Pipeline::run (the array's conversion, the GIL, the Result); overhead_percent: overhead_us
//   over cpp_us;
// - BM_CppPipelineRun2Threads, BM_PythonClassify2Threads (shipped, mug, 10k points, wall time): two
//   threads with a Pipeline each at once. The time per call of each thread equals one thread's if
//   the two run in parallel (the GIL released) and doubles if they take turns (on an otherwise
//   idle machine with two cores).
//
// Every timed loop alternates between two samples (seeds 7 and 8), as bench_pipeline does.
#include <pcl_grasp/pipeline/pipeline.h>
#include <pcl_grasp/pipeline/pipeline_config.h>

#include "bench_support.h"

#include <benchmark/benchmark.h>

#include <pybind11/embed.h>
#include <pybind11/numpy.h>

#include <algorithm>
#include <array>
#include <ctime>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace py = pybind11;

namespace
{
using pcl_grasp_bench::Cloud;

const std::vector<std::string> kObjects = {"mug", "bottle", "bowl"};
const std::vector<std::int64_t> kSizes = {1000, 10000, 100000};
constexpr std::int64_t kThreadedSize = 10000;

/** Configuration name -> file. */
std::map<std::string, std::string> config_files;

/** pipeline.yaml without its outlier stage, in the temporary folder. */
std::string
writeNoOutliersConfig()
{
  const std::filesystem::path shipped = pcl_grasp::defaultConfigPath();
  const pcl_grasp::PipelineConfig config = pcl_grasp::loadPipelineConfig(shipped.string());
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "pcl_grasp_bench_python_no_outliers.yaml";
  std::ofstream out(path);
  out << "filters:\n  - type: voxel_grid\n    leaf_size_m: 0.003\n    min_points_per_voxel: 1\n"
      << "alignment: {up: [0, 0, 1], normalize_yaw: true, centre: bounding_box}\n"
      << "signature: " << config.signature << "\nmodel: " << shipped.parent_path().string()
      << "\n";
  return path.string();
}

/** The clouds as float64 (N, 3) C-order arrays (GIL held). */
std::array<py::array_t<double>, 2>
asArrays(const std::array<Cloud::ConstPtr, 2>& clouds)
{
  std::array<py::array_t<double>, 2> out;
  for (std::size_t i = 0; i < 2; ++i) {
    const Cloud& cloud = *clouds[i];
    py::array_t<double> array({static_cast<py::ssize_t>(cloud.size()), py::ssize_t{3}});
    auto r = array.mutable_unchecked<2>();
    for (std::size_t p = 0; p < cloud.size(); ++p)
      for (py::ssize_t c = 0; c < 3; ++c)
        r(static_cast<py::ssize_t>(p), c) = cloud[p].data[c];
    out[i] = array;
  }
  return out;
}

double
median(std::vector<double> values)
{
  if (values.empty())
    return 0.0;
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

void
BM_CppPipelineRun(benchmark::State& state, const std::string& config, const std::string& kind)
{
  // Loading a bundle is not thread-safe (libsvm switches the process's locale): one at a time.
  static std::mutex construction;
  std::unique_lock<std::mutex> constructing(construction);
  pcl_grasp::Pipeline<pcl::PointXYZ> pipeline(pcl_grasp::loadPipelineConfig(config_files.at(config)));
  constructing.unlock();
  const auto inputs = pcl_grasp_bench::sampledObjects(kind, state.range(0));
  pcl_grasp::PipelineResult result;
  std::size_t call = 0;
  for (auto _ : state) {
    result = pipeline.run(inputs[call++ % 2]);
    benchmark::DoNotOptimize(result.grasp.position.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetLabel(result.label);
}

void
BM_PythonClassify(benchmark::State& state, const std::string& config, const std::string& kind)
{
  const auto clouds = pcl_grasp_bench::sampledObjects(kind, state.range(0));
  const py::gil_scoped_acquire gil;
  py::object classify;
  std::array<py::array_t<double>, 2> inputs;
  try {
    classify = py::module_::import("pcl_grasp")
                   .attr("Pipeline")(config_files.at(config))
                   .attr("classify");
    inputs = asArrays(clouds);
  }
  catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  std::string label, error;
  std::size_t call = 0;
  {
    // Not held between calls: with two threads, one waiting at the benchmark's barriers while
    // holding the GIL would stop the other.
    const py::gil_scoped_release between_calls;
    for (auto _ : state) {
      const py::gil_scoped_acquire during_call;
      try {
        const py::object result = classify(inputs[call++ % 2]);
        label = result.attr("label").cast<std::string>();
        const py::object position = result.attr("grasp").attr("position");
        benchmark::DoNotOptimize(position.ptr());
      }
      catch (const std::exception& e) {
        error = e.what();
        state.SkipWithError(error.c_str());
        break;
      }
    }
  }
  if (!error.empty())
    return;
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetLabel(label);
}

/** This thread's CPU time, microseconds: unlike the wall clock, not inflated when another
 * process on the shared machine takes the core mid-call. */
double
threadCpuMicroseconds()
{
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return 1e6 * static_cast<double>(now.tv_sec) + 1e-3 * static_cast<double>(now.tv_nsec);
}

void
BM_BindingOverhead(benchmark::State& state, const std::string& config, const std::string& kind)
{
  const auto clouds = pcl_grasp_bench::sampledObjects(kind, state.range(0));
  const py::gil_scoped_acquire gil;
  std::unique_ptr<pcl_grasp::Pipeline<pcl::PointXYZ>> pipeline;
  py::object classify;
  std::array<py::array_t<double>, 2> inputs;
  try {
    pipeline = std::make_unique<pcl_grasp::Pipeline<pcl::PointXYZ>>(
        pcl_grasp::loadPipelineConfig(config_files.at(config)));
    classify = py::module_::import("pcl_grasp")
                   .attr("Pipeline")(config_files.at(config))
                   .attr("classify");
    inputs = asArrays(clouds);
  }
  catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  // [kind][sample]: kind 0 C++, 1 Python.
  std::array<std::array<std::vector<double>, 2>, 2> times_us;
  pcl_grasp::PipelineResult cpp_result;
  std::string python_label;
  constexpr std::array<int, 4> kKinds = {0, 1, 1, 0};
  for (auto _ : state) {
    for (std::size_t call = 0; call < kKinds.size(); ++call) {
      const std::size_t sample = call % 2;
      const double start = threadCpuMicroseconds();
      if (kKinds[call] == 0) {
        cpp_result = pipeline->run(clouds[sample]);
        times_us[0][sample].push_back(threadCpuMicroseconds() - start);
        benchmark::DoNotOptimize(cpp_result.grasp.position.data());
      }
      else {
        const py::object result = classify(inputs[sample]);
        python_label = result.attr("label").cast<std::string>();
        const py::object position = result.attr("grasp").attr("position");
        times_us[1][sample].push_back(threadCpuMicroseconds() - start);
        benchmark::DoNotOptimize(position.ptr());
      }
    }
  }
  const auto typical = [&](int kind) {
    return 0.5 * (median(times_us[kind][0]) + median(times_us[kind][1]));
  };
  const double cpp_us = typical(0), python_us = typical(1);
  state.counters["cpp_us"] = cpp_us;
  state.counters["python_us"] = python_us;
  state.counters["overhead_us"] = python_us - cpp_us;
  state.counters["overhead_percent"] = 100.0 * (python_us - cpp_us) / cpp_us;
  state.SetLabel(cpp_result.label == python_label ? python_label : "labels differ");
}

void
registerBenchmarks()
{
  for (const auto& [config, file] : config_files) {
    for (const auto& kind : kObjects) {
      const std::string suffix = "/" + config + "/" + kind;
      auto* cpp = benchmark::RegisterBenchmark(
          ("BM_CppPipelineRun" + suffix).c_str(),
          [config = config, kind](benchmark::State& s) { BM_CppPipelineRun(s, config, kind); });
      auto* python = benchmark::RegisterBenchmark(
          ("BM_PythonClassify" + suffix).c_str(),
          [config = config, kind](benchmark::State& s) { BM_PythonClassify(s, config, kind); });
      for (const auto n : kSizes) {
        cpp->Arg(n);
        python->Arg(n);
      }
      cpp->Unit(benchmark::kMillisecond);
      python->Unit(benchmark::kMillisecond);
      auto* overhead = benchmark::RegisterBenchmark(
          ("BM_BindingOverhead" + suffix).c_str(),
          [config = config, kind](benchmark::State& s) { BM_BindingOverhead(s, config, kind); });
      for (const auto n : kSizes)
        overhead->Arg(n);
      overhead->Unit(benchmark::kMillisecond);
    }
  }
  benchmark::RegisterBenchmark("BM_CppPipelineRun2Threads/shipped/mug",
                               [](benchmark::State& s) { BM_CppPipelineRun(s, "shipped", "mug"); })
      ->Arg(kThreadedSize)
      ->Threads(2)
      ->UseRealTime()
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_PythonClassify2Threads/shipped/mug",
                               [](benchmark::State& s) { BM_PythonClassify(s, "shipped", "mug"); })
      ->Arg(kThreadedSize)
      ->Threads(2)
      ->UseRealTime()
      ->Unit(benchmark::kMillisecond);
}
}  // namespace

int
main(int argc, char** argv)
{
  const py::scoped_interpreter interpreter;
  py::module_::import("sys").attr("path").attr("insert")(0, PCL_GRASP_PYTHON_BUILD_DIR);
  py::module_::import("pcl_grasp");
  config_files = {{"shipped", pcl_grasp::defaultConfigPath()},
                  {"no_outliers", writeNoOutliersConfig()}};
  // Set up before any benchmark thread starts: the clouds (sampledObjects caches them) and
  // pybind11's numpy lookup (a function-local static, initialised here rather than by two threads
  // at once).
  (void)py::dtype::of<double>();
  for (const auto& kind : kObjects)
    for (const auto n : kSizes)
      pcl_grasp_bench::sampledObjects(kind, n);
  registerBenchmarks();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv))
    return 1;
  {
    // The benchmarks take the GIL when they need it; the binding releases it while it runs.
    const py::gil_scoped_release release;
    benchmark::RunSpecifiedBenchmarks();
  }
  benchmark::Shutdown();
  return 0;
}
