file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()
run(${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${prefix})
run(${CMAKE_COMMAND} -S ${CONSUMER_SOURCE_DIR} -B ${WORK_DIR}/build -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
    # The project's own compiler, and in a sanitizer build the sanitizer runtimes its libraries need.
    -DCMAKE_C_COMPILER=${CONSUMER_C_COMPILER} -DCMAKE_CXX_COMPILER=${CONSUMER_CXX_COMPILER}
    "-DCMAKE_EXE_LINKER_FLAGS=${CONSUMER_LINK_FLAGS}")
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run(${WORK_DIR}/build/consumer)
if(NOT last_output MATCHES "consumer: ok")
  message(FATAL_ERROR "consumer printed: ${last_output}")
endif()
message(STATUS "${last_output}")

if(PYTHON_EXECUTABLE)
  set(site_packages ${prefix}/${PYTHON_INSTALL_DIR})
  if(NOT EXISTS ${site_packages}/pcl_grasp/__init__.py)
    message(FATAL_ERROR "cmake --install put no pcl_grasp package in ${site_packages}")
  endif()
  set(python_env PYTHONPATH=${site_packages} PCL_GRASP_INSTALL_PREFIX=${prefix})
  if(PYTHON_PRELOAD)
    # A sanitizer build: the ASan runtime preloaded into the uninstrumented interpreter, without
    # the leak check in Python alone (why: test/python/CMakeLists.txt).
    list(APPEND python_env LD_PRELOAD=${PYTHON_PRELOAD} "ASAN_OPTIONS=$ENV{ASAN_OPTIONS}:detect_leaks=0")
  endif()
  # From the work folder (no build tree on sys.path), without the user's site-packages.
  execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=PCL_GRASP_DEFAULT_CONFIG ${python_env}
                          ${PYTHON_EXECUTABLE} -s ${PYTHON_CHECK}
                  WORKING_DIRECTORY ${WORK_DIR}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "python: ok")
    message(FATAL_ERROR "the installed Python package failed (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endif()
