cmake_minimum_required(VERSION 3.16)
# C is needed because Debian's VTK (pulled in by PCL's CMake config) links MPI::MPI_C.
project(pcl_grasp VERSION 0.1.0 DESCRIPTION "Object classification and grasp estimation for PCL" LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(PCL_GRASP_BUILD_TESTS "Build the unit tests" ON)
option(PCL_GRASP_BUILD_APPS "Build the command-line apps" ON)
option(PCL_GRASP_BUILD_BENCHMARKS "Build the Google Benchmark binaries" ON)
# PCL_GRASP_BUILD_PYTHON (the pybind11 module, python/) is defined in cmake/pcl_grasp_python.cmake:
# ON where Python 3 with its headers and numpy, and pybind11, are found.

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

include(cmake/pcl_grasp_sanitizers.cmake)

include(GNUInstallDirs)
# Installed apps and libraries find the project's own shared libraries without LD_LIBRARY_PATH.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
include(CMakePackageConfigHelpers)
include(cmake/pcl_grasp_dependencies.cmake)
include(cmake/pcl_grasp_module.cmake)
include(cmake/pcl_grasp_python.cmake)

# The modules bottom to top (docs/architecture.md); each folder defines its own target.
add_subdirectory(pcl_grasp/core)
add_subdirectory(pcl_grasp/synthetic)
add_subdirectory(filters)
add_subdirectory(segmentation)
add_subdirectory(pcl_grasp/io)
add_subdirectory(features)
add_subdirectory(classifiers)
add_subdirectory(grasping)
add_subdirectory(pcl_grasp/pipeline)
add_subdirectory(pcl_grasp/evaluation)
add_subdirectory(pcl_grasp/render)

# The umbrella target a user links: pcl_grasp::pcl_grasp.
add_library(pcl_grasp INTERFACE)
get_property(PCL_GRASP_MODULE_TARGETS GLOBAL PROPERTY PCL_GRASP_MODULES)
target_link_libraries(pcl_grasp INTERFACE ${PCL_GRASP_MODULE_TARGETS})
install(TARGETS pcl_grasp EXPORT pcl_grasp_targets)

if(PCL_GRASP_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(PCL_GRASP_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# The ROS 1 node and nodelet (docs/ros.md): PCL_GRASP_BUILD_ROS is ON where Debian's ROS packages
# are found (scripts/setup installs them).
include(cmake/pcl_grasp_ros.cmake)
if(PCL_GRASP_BUILD_ROS)
  add_subdirectory(ros)
endif()

install(DIRECTORY models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/pcl_grasp/models)

configure_package_config_file(cmake/pcl_grasp-config.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/pcl_grasp-config.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pcl_grasp)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/pcl_grasp-config-version.cmake"
  COMPATIBILITY SameMinorVersion)
install(EXPORT pcl_grasp_targets NAMESPACE pcl_grasp:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pcl_grasp)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/pcl_grasp-config.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/pcl_grasp-config-version.cmake"
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pcl_grasp)

if(PCL_GRASP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
if(PCL_GRASP_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
