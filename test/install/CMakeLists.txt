# Installs the project into a scratch prefix, builds a tiny consumer against it with
# find_package(pcl_grasp) and runs it; where the Python module is built, imports the installed
# package with PYTHONPATH at the prefix's site-packages folder alone and classifies with it.
add_test(NAME install.ConsumerBuildsAgainstInstallTree
  COMMAND ${CMAKE_COMMAND}
    -DPROJECT_BINARY_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_work
    -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
    -DCONSUMER_C_COMPILER=${CMAKE_C_COMPILER}
    -DCONSUMER_CXX_COMPILER=${CMAKE_CXX_COMPILER}
    "-DCONSUMER_LINK_FLAGS=$<$<BOOL:${PCL_GRASP_SANITIZE}>:-fsanitize=address,undefined>"
    # The Python package, when built: imported from the prefix alone.
    "-DPYTHON_EXECUTABLE=$<$<BOOL:${PCL_GRASP_BUILD_PYTHON}>:${Python3_EXECUTABLE}>"
    -DPYTHON_INSTALL_DIR=${PCL_GRASP_PYTHON_INSTALL_DIR}
    -DPYTHON_PRELOAD=${PCL_GRASP_PYTHON_PRELOAD}
    -DPYTHON_CHECK=${CMAKE_CURRENT_SOURCE_DIR}/check_python_package.py
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(install.ConsumerBuildsAgainstInstallTree PROPERTIES LABELS install TIMEOUT 900)
