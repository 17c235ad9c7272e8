# The Python module's tests (pytest, Debian's python3-pytest): one CTest test per file,
# python.<file>, run with the interpreter the module was built for and PYTHONPATH at the build
# tree's package. They make their objects with the apps and compare with pcl_grasp_classify, so
# they exist only where the apps are built.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest"
                RESULT_VARIABLE _pytest_missing OUTPUT_QUIET ERROR_QUIET)
if(_pytest_missing)
  message(WARNING "${Python3_EXECUTABLE} has no pytest (Debian: python3-pytest, installed by "
                  "scripts/setup): the python.* tests will fail")
endif()

set(environment
  "PYTHONPATH=${PCL_GRASP_PYTHON_BUILD_DIR}"
  "PYTHONDONTWRITEBYTECODE=1"
  "PCL_GRASP_BIN_DIR=${PROJECT_BINARY_DIR}/bin"
  "PCL_GRASP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
# A sanitizer build: Debian's interpreter is not instrumented, so the ASan runtime is preloaded
# into it (the module and the libraries are instrumented and use it). LeakSanitizer is off in the
# Python processes alone: the interpreter leaves hundreds of its own objects unfreed at exit by
# design, reported with stacks that end in python3.11 frames without symbols, and a suppression
# of those frames would also hide a leak in the module (every call into it comes from them). The
# library's leaks are checked by the C++ tests, and the apps these tests run get the leak check
# back (conftest.app_environment). Every other ASan and UBSan check stays on in the Python tests.
set(environment_modification "")
if(PCL_GRASP_PYTHON_PRELOAD)
  list(APPEND environment "LD_PRELOAD=${PCL_GRASP_PYTHON_PRELOAD}")
  set(environment_modification "ASAN_OPTIONS=string_append::detect_leaks=0")
endif()

file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file ${python_tests})
  get_filename_component(name ${file} NAME_WE)
  string(REGEX REPLACE "^test_" "" name ${name})
  # -p no:cacheprovider: nothing written into the source tree.
  add_test(NAME python.${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.${name} PROPERTIES ENVIRONMENT "${environment}" LABELS python
                                                 TIMEOUT 600)
  if(environment_modification)
    set_tests_properties(python.${name} PROPERTIES
                         ENVIRONMENT_MODIFICATION "${environment_modification}")
  endif()
endforeach()
