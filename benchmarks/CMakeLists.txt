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
