# Fuzz targets (see docs/hardening.md). Each fuzz_<name>.cpp defines LLVMFuzzerTestOneInput for one
# input path. With PCL_GRASP_FUZZ they link libFuzzer (pcl_grasp_fuzz_<name>); in every build they
# are also linked with replay_main.cpp (pcl_grasp_replay_<name>), and CTest replays the generated
# seed corpora and the kept regression inputs (regressions/<fuzz_name>/) through them.
add_library(pcl_grasp_fuzz_support STATIC fuzz_support.cpp geometry_loader_fuzzing.cpp
                                          pipeline_fuzzing.cpp)
target_link_libraries(pcl_grasp_fuzz_support PUBLIC pcl_grasp)
target_compile_definitions(pcl_grasp_fuzz_support PRIVATE
  PCL_GRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(pcl_grasp_make_fuzz_seeds make_fuzz_seeds.cpp)
target_link_libraries(pcl_grasp_make_fuzz_seeds PRIVATE pcl_grasp)
target_compile_definitions(pcl_grasp_make_fuzz_seeds PRIVATE
  PCL_GRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

set(PCL_GRASP_FUZZ_SEEDS "${CMAKE_CURRENT_BINARY_DIR}/seeds")
add_test(NAME fuzz.make_seeds COMMAND pcl_grasp_make_fuzz_seeds ${PCL_GRASP_FUZZ_SEEDS})
set_tests_properties(fuzz.make_seeds PROPERTIES FIXTURES_SETUP fuzz_seeds LABELS fuzz)

file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
list(FILTER fuzz_sources EXCLUDE REGEX ".*/fuzz_support\\.cpp$")
foreach(source ${fuzz_sources})
  get_filename_component(name ${source} NAME_WE)   # fuzz_<what>
  string(REGEX REPLACE "^fuzz_" "" what ${name})
  add_executable(pcl_grasp_replay_${what} ${source} replay_main.cpp)
  target_link_libraries(pcl_grasp_replay_${what} PRIVATE pcl_grasp_fuzz_support)
  set(inputs ${PCL_GRASP_FUZZ_SEEDS}/${name})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  endif()
  add_test(NAME fuzz.${what}.replay COMMAND pcl_grasp_replay_${what} ${inputs})
  set_tests_properties(fuzz.${what}.replay PROPERTIES FIXTURES_REQUIRED fuzz_seeds LABELS fuzz)
  if(PCL_GRASP_FUZZ)
    add_executable(pcl_grasp_fuzz_${what} ${source})
    target_link_libraries(pcl_grasp_fuzz_${what} PRIVATE pcl_grasp_fuzz_support)
    target_link_options(pcl_grasp_fuzz_${what} PRIVATE -fsanitize=fuzzer)
    set_target_properties(pcl_grasp_fuzz_${what} PROPERTIES
      RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  endif()
endforeach()
