find_package(GTest REQUIRED)
include(GoogleTest)

# Helpers shared by the tests (temporary folders, file writers for fixtures).
file(GLOB support_sources CONFIGURE_DEPENDS support/*.cpp)
add_library(pcl_grasp_test_support STATIC ${support_sources})
target_include_directories(pcl_grasp_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(pcl_grasp_test_support PUBLIC pcl_grasp GTest::gtest)
target_compile_definitions(pcl_grasp_test_support PUBLIC
  PCL_GRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PCL_GRASP_BINARY_DIR="${PROJECT_BINARY_DIR}")

# One binary per test file, test/<module>/test_<stage>.cpp -> pcl_grasp_test_<module>_<stage>, so
# that a broken file blocks only its own tests; tests are named <module>.<Suite>.<Case> in CTest.
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/test_*.cpp)
# test/ros/ needs ROS and registers its own (below).
list(FILTER test_sources EXCLUDE REGEX ".*/ros/test_[^/]*\\.cpp$")
foreach(source ${test_sources})
  get_filename_component(stage ${source} NAME_WE)
  get_filename_component(module_dir ${source} DIRECTORY)
  get_filename_component(module ${module_dir} NAME)
  string(REGEX REPLACE "^test_" "" stage ${stage})
  set(target pcl_grasp_test_${module}_${stage})
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE pcl_grasp_test_support GTest::gtest_main)
  if(module STREQUAL "apps" AND TARGET pcl_grasp_apps_marker)
    add_dependencies(${target} pcl_grasp_apps_marker)
  endif()
  gtest_discover_tests(${target} TEST_PREFIX "${module}." DISCOVERY_TIMEOUT 120
                       WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                       PROPERTIES LABELS ${module})
endforeach()

# The table of bad inputs (docs/hardening.md): runs the built pcl_grasp_classify on each, so it
# exists only where the apps are built; ctest does not build them, `cmake --build` does.
find_package(Python3 COMPONENTS Interpreter)
if(TARGET pcl_grasp_apps_marker AND Python3_Interpreter_FOUND)
  add_test(NAME apps.bad_inputs
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/bad_inputs.py --check
                   --build-dir ${PROJECT_BINARY_DIR})
  set_tests_properties(apps.bad_inputs PROPERTIES LABELS apps TIMEOUT 900)
endif()

add_subdirectory(install)
add_subdirectory(fuzz)
if(PCL_GRASP_BUILD_PYTHON AND TARGET pcl_grasp_apps_marker)
  add_subdirectory(python)
endif()
if(PCL_GRASP_BUILD_ROS)
  add_subdirectory(ros)
endif()
