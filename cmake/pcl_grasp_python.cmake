# The Python module's dependencies: an interpreter with its headers and numpy, and pybind11.
# PCL_GRASP_BUILD_PYTHON defaults to ON when they are all found.
#
# The interpreter is Debian's /usr/bin/python3 unless Python3_EXECUTABLE says otherwise: FindPython3
# would otherwise take the first python3 on PATH (a pyenv or a virtualenv), whose headers, numpy
# and site-packages need not match the Debian packages scripts/setup installs.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the module is built for")
endif()
find_package(Python3 3.8 COMPONENTS Interpreter Development.Module NumPy
             OPTIONAL_COMPONENTS Development.Embed)
if(Python3_Interpreter_FOUND AND Python3_Development.Module_FOUND AND Python3_NumPy_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
set(_pcl_grasp_python_found OFF)
if(Python3_Development.Module_FOUND AND Python3_NumPy_FOUND AND pybind11_FOUND)
  set(_pcl_grasp_python_found ON)
endif()

option(PCL_GRASP_BUILD_PYTHON "Build the pcl_grasp Python module (pybind11)" ${_pcl_grasp_python_found})
if(PCL_GRASP_BUILD_PYTHON AND NOT _pcl_grasp_python_found)
  message(FATAL_ERROR "PCL_GRASP_BUILD_PYTHON needs Python 3 with its headers and numpy, and "
                      "pybind11 (Debian: python3-dev python3-numpy pybind11-dev; scripts/setup "
                      "installs them); found: interpreter ${Python3_EXECUTABLE}, module headers "
                      "${Python3_Development.Module_FOUND}, numpy ${Python3_NumPy_FOUND}, "
                      "pybind11 ${pybind11_FOUND}")
endif()

if(PCL_GRASP_BUILD_PYTHON)
  # Where `cmake --install` puts the package, relative to the prefix: a folder the interpreter
  # searches under that prefix. Debian's interpreter searches lib/python3.X/dist-packages under
  # both /usr and /usr/local (its own scheme, not posix_prefix's site-packages); other
  # interpreters use their posix_prefix scheme.
  execute_process(
    COMMAND ${Python3_EXECUTABLE} -c [=[
import sys, sysconfig
if "deb_system" in sysconfig.get_scheme_names():
    print("lib/python%d.%d/dist-packages" % sys.version_info[:2], end="")
else:
    print(sysconfig.get_path("platlib", "posix_prefix", vars={"base": "", "platbase": ""}).lstrip("/"), end="")
]=]
    OUTPUT_VARIABLE _pcl_grasp_python_dir RESULT_VARIABLE _pcl_grasp_python_rc)
  if(NOT _pcl_grasp_python_rc EQUAL 0 OR _pcl_grasp_python_dir STREQUAL "")
    message(FATAL_ERROR "${Python3_EXECUTABLE} could not say where its packages go")
  endif()
  set(PCL_GRASP_PYTHON_INSTALL_DIR "${_pcl_grasp_python_dir}" CACHE STRING
      "Where cmake --install puts the pcl_grasp Python package, relative to the prefix")
  message(STATUS "pcl_grasp Python module: ${Python3_EXECUTABLE} (${Python3_VERSION}), pybind11 "
                 "${pybind11_VERSION}, installed to <prefix>/${PCL_GRASP_PYTHON_INSTALL_DIR}")
endif()

# An interpreter that is not instrumented can load the sanitized module only with the sanitizer's
# shared runtime loaded first (the executables link it statically, the module expects it from its
# host): the tests that start Python set LD_PRELOAD to it in a sanitizer build.
set(PCL_GRASP_PYTHON_PRELOAD "")
if(PCL_GRASP_BUILD_PYTHON AND PCL_GRASP_SANITIZE)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    set(_pcl_grasp_asan_runtime libclang_rt.asan-${CMAKE_SYSTEM_PROCESSOR}.so)
  else()
    set(_pcl_grasp_asan_runtime libasan.so)
  endif()
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=${_pcl_grasp_asan_runtime}
                  OUTPUT_VARIABLE PCL_GRASP_PYTHON_PRELOAD OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT IS_ABSOLUTE "${PCL_GRASP_PYTHON_PRELOAD}" OR NOT EXISTS "${PCL_GRASP_PYTHON_PRELOAD}")
    message(FATAL_ERROR "the sanitizer's shared runtime ${_pcl_grasp_asan_runtime} was not found "
                        "(${CMAKE_CXX_COMPILER} -print-file-name gave '${PCL_GRASP_PYTHON_PRELOAD}'); "
                        "configure with -DPCL_GRASP_BUILD_PYTHON=OFF or install it "
                        "(Debian: libclang-rt-14-dev)")
  endif()
endif()

# The importable package in the build tree: PYTHONPATH=${PCL_GRASP_PYTHON_BUILD_DIR}.
set(PCL_GRASP_PYTHON_BUILD_DIR ${PROJECT_BINARY_DIR}/python)
