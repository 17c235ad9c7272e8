# Installs the project into a scratch prefix, builds a tiny consumer against it with
# find_package(pcl_grasp) and runs it.
add_test(NAME install.ConsumerBuildsAgainstInstallTree
  COMMAND ${CMAKE_COMMAND}
    -DPROJECT_BINARY_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_work
    -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
    -DCONSUMER_C_COMPILER=${CMAKE_C_COMPILER}
    -DCONSUMER_CXX_COMPILER=${CMAKE_CXX_COMPILER}
    "-DCONSUMER_LINK_FLAGS=$<$<BOOL:${PCL_GRASP_SANITIZE}>:-fsanitize=address,undefined>"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(install.ConsumerBuildsAgainstInstallTree PROPERTIES LABELS install TIMEOUT 900)
