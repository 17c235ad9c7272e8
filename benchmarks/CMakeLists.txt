# Google Benchmark binaries, one per module: benchmarks/bench_<module>.cpp -> <build>/bin/bench_<module>.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS bench_*.cpp)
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
