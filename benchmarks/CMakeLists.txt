# Google Benchmark binaries, one per module: benchmarks/bench_<module>.cpp -> <build>/bin/bench_<module>.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS bench_*.cpp)
# bench_python embeds the interpreter the module is built for and imports the module from the
# build tree: only where both are there.
if(NOT (PCL_GRASP_BUILD_PYTHON AND TARGET Python3::Python))
  list(FILTER bench_sources EXCLUDE REGEX ".*/bench_python\\.cpp$")
endif()
add_custom_target(pcl_grasp_benchmarks)
foreach(source ${bench_sources})
  get_filename_component(bench ${source} NAME_WE)
  add_executable(${bench} ${source})
  target_link_libraries(${bench} PRIVATE pcl_grasp benchmark::benchmark)
  # bench_scene finds the datasets next to the source tree (DATASET_DIR overrides).
  target_compile_definitions(${bench} PRIVATE PCL_GRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${bench} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  add_dependencies(pcl_grasp_benchmarks ${bench})
endforeach()
if(TARGET bench_python)
  target_link_libraries(bench_python PRIVATE pybind11::embed)
  target_compile_definitions(bench_python PRIVATE
    PCL_GRASP_PYTHON_BUILD_DIR="${PCL_GRASP_PYTHON_BUILD_DIR}")
  add_dependencies(bench_python pcl_grasp_python)
endif()

# Smoke runs: every benchmark that uses the shipped bundle runs once at its smallest size, so that
# a bundle the benchmarks do not match (a signature of another length) fails the tests, not the
# next benchmark run. The figures come from scripts/benchmarks, never from these.
set(smoke_filters
  "bench_classifiers=.*"
  "bench_pipeline=BM_Pipeline/.*/1000$"
  "bench_python=BM_(CppPipelineRun|PythonClassify)/.*/1000$")
foreach(entry ${smoke_filters})
  string(REPLACE "=" ";" parts "${entry}")
  list(GET parts 0 bench)
  list(GET parts 1 filter)
  if(TARGET ${bench})
    add_test(NAME benchmarks.smoke.${bench}
             COMMAND ${bench} --benchmark_filter=${filter} --benchmark_min_time=0.001)
    set_tests_properties(benchmarks.smoke.${bench} PROPERTIES LABELS benchmarks TIMEOUT 300)
  endif()
endforeach()
