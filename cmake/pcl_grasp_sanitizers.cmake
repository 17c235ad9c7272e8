# PCL_GRASP_SANITIZE: AddressSanitizer + UndefinedBehaviorSanitizer for everything built here
# (library, apps, tests, benchmarks). Any undefined behaviour aborts (no recovery), so that a test
# or fuzz run fails on it. Third-party libraries (PCL, libsvm, OpenCV, yaml-cpp) stay uninstrumented.
#
# PCL_GRASP_FUZZ: libFuzzer targets in test/fuzz (clang only). Implies PCL_GRASP_SANITIZE and adds
# coverage instrumentation (-fsanitize=fuzzer-no-link) to every target so that the fuzzers see the
# library's branches. Without it, the same fuzz targets are built as plain replay programs that the
# test suite runs over the seed corpora and the kept regression inputs.
option(PCL_GRASP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PCL_GRASP_FUZZ "Build the libFuzzer targets (clang; implies PCL_GRASP_SANITIZE)" OFF)

if(PCL_GRASP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PCL_GRASP_FUZZ needs clang (libFuzzer), e.g. "
                        "-DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14; "
                        "this build uses ${CMAKE_CXX_COMPILER_ID}")
  endif()
  set(PCL_GRASP_SANITIZE ON CACHE BOOL "" FORCE)
endif()

if(PCL_GRASP_SANITIZE)
  set(_pcl_grasp_sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=all
                                -fno-omit-frame-pointer)
  add_compile_options(${_pcl_grasp_sanitize_flags})
  add_link_options(${_pcl_grasp_sanitize_flags})
  if(PCL_GRASP_FUZZ)
    add_compile_options(-fsanitize=fuzzer-no-link)
  endif()
endif()
