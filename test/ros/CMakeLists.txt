# The ROS part's tests (docs/ros.md), only where PCL_GRASP_BUILD_ROS is on.
#
# Unit tests without a master: test_<what>.cpp -> pcl_grasp_test_ros_<what>, CTest names
# ros.<Suite>.<Case>, as test/CMakeLists.txt does for the modules.
file(GLOB ros_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${ros_test_sources})
  get_filename_component(stage ${source} NAME_WE)
  string(REGEX REPLACE "^test_" "" stage ${stage})
  set(target pcl_grasp_test_ros_${stage})
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE pcl_grasp_ros pcl_grasp_ros_deps::rosbag GTest::gtest_main)
  gtest_discover_tests(${target} TEST_PREFIX "ros." DISCOVERY_TIMEOUT 120
                       PROPERTIES LABELS ros)
endforeach()

# Against the real middleware: ros/scripts/rosmaster_session.py starts a rosmaster on a free
# loopback port, sets the node's parameters on it, starts the node (or the nodelet, or roslaunch
# with the shipped launch files), runs one case of the client, and stops everything it started.
add_executable(pcl_grasp_ros_node_client node_client.cpp)
target_link_libraries(pcl_grasp_ros_node_client PRIVATE pcl_grasp_ros pcl_grasp_ros_deps::rosbag
                                                        GTest::gtest)
target_include_directories(pcl_grasp_ros_node_client PRIVATE ${PROJECT_SOURCE_DIR}/test/support)
# PCL_GRASP_SOURCE_DIR: the real Kinect frames next to the source tree (DATASET_DIR overrides).
target_compile_definitions(pcl_grasp_ros_node_client PRIVATE
  PCL_GRASP_ROSBAG="${PCL_GRASP_ROSBAG}" PCL_GRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(pcl_grasp_ros_node_client pcl_grasp_node pcl_grasp_nodelet)

set(session ${PCL_GRASP_ROS_PYTHON} ${PROJECT_SOURCE_DIR}/ros/scripts/rosmaster_session.py
            --rosmaster ${PCL_GRASP_ROSMASTER} --package-path ${PROJECT_BINARY_DIR}/ros
            --timeout 240)
# Each session takes 3-15 s in the Release build (about 36 s for the whole label with -j2); the
# timeouts only stop a hung one well before CI's hour: the session ends its client after 240 s,
# CTest the session after 300 s (the session's children die with it).
set(node $<TARGET_FILE:pcl_grasp_node>)
set(client $<TARGET_FILE:pcl_grasp_ros_node_client>)
# These run under ./scripts/test --sanitize too (27 tests, about a minute with -j2): the node, the
# client and the nodelet library are ours and instrumented; Debian's ROS libraries are not, which
# AddressSanitizer allows. The nodelet's library is instrumented but Debian's nodelet program is
# not: the sanitizers' runtime has to be loaded first (leak checks off in that program only).
set(nodelet_prefix "")
if(PCL_GRASP_SANITIZE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libclang_rt.asan-x86_64.so
                  OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(nodelet_prefix "env LD_PRELOAD=${asan_runtime} ASAN_OPTIONS=detect_leaks=0")
endif()

# ros_node_test(<name> CASE <Suite.Case> [PARAMS name=json...] [BACKGROUND 'cmd'...]): CTest
# ros.<name>, one client case against what BACKGROUND starts (default: pcl_grasp_node).
function(ros_node_test name)
  cmake_parse_arguments(ARG "" "CASE" "PARAMS;BACKGROUND" ${ARGN})
  set(params "")
  foreach(p ${ARG_PARAMS})
    list(APPEND params --param /pcl_grasp_node/${p})
  endforeach()
  if(NOT ARG_BACKGROUND)
    set(ARG_BACKGROUND "${node}")
  endif()
  set(background "")
  foreach(b ${ARG_BACKGROUND})
    list(APPEND background --background "${b}")
  endforeach()
  add_test(NAME ros.${name}
           COMMAND ${session} ${params} ${background} --
                   ${client} --gtest_filter=${ARG_CASE} --node=/pcl_grasp_node)
  set_tests_properties(ros.${name} PROPERTIES LABELS "ros;rosmaster" TIMEOUT 300)
endfunction()

ros_node_test(node.Scene.OrganizedFrameMatchesLibrary CASE Scene.OrganizedFrameMatchesLibrary)
# A real Kinect frame where the datasets are (skipped, and reported so by CTest, where not).
ros_node_test(node.Scene.RealKinectFrameMatchesLibrary CASE Scene.RealKinectFrameMatchesLibrary)
set_tests_properties(ros.node.Scene.RealKinectFrameMatchesLibrary PROPERTIES
                     SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
# ~config and ~model: a configuration of the test's own, the shipped bundle given as ~model.
ros_node_test(node.Scene.ConfigAndModelParametersAreUsed CASE Scene.ConfigAndModelParametersAreUsed
              PARAMS config=${CMAKE_CURRENT_SOURCE_DIR}/coarse_scene.yaml
                     model=${PROJECT_SOURCE_DIR}/models/default)
ros_node_test(node.Scene.ColouredUnorganizedFrameMatchesLibrary
              CASE Scene.ColouredUnorganizedFrameMatchesLibrary)
ros_node_test(node.Scene.ResultsInTargetFrameAndCameraFromTf
              CASE Scene.ResultsInTargetFrameAndCameraFromTf
              PARAMS target_frame=base_link camera_frame=camera_optical up_frame=base_link
                     tf_timeout=600)
ros_node_test(node.Object.SegmentedObjectMatchesLibrary CASE Object.SegmentedObjectMatchesLibrary
              PARAMS mode=object)
ros_node_test(node.Errors.BadMessagesAreReportedAndDropped
              CASE Errors.BadMessagesAreReportedAndDropped
              PARAMS target_frame=base_link queue_size=20 error_period=600 tf_timeout=10)
ros_node_test(node.Load.OnlyTheLatestCloudWaits CASE Load.OnlyTheLatestCloudWaits
              PARAMS target_frame=base_link tf_timeout=600)
ros_node_test(node.Bag.EveryFrameOfAPlayedBagGetsOneResult
              CASE Bag.EveryFrameOfAPlayedBagGetsOneResult PARAMS queue_size=10)
# The same node as a nodelet, alone in its process and loaded into a manager by the launch file.
ros_node_test(nodelet.Scene.OrganizedFrameMatchesLibrary CASE Scene.OrganizedFrameMatchesLibrary
              BACKGROUND "${nodelet_prefix} ${PCL_GRASP_NODELET} standalone pcl_grasp_ros/GraspNodelet __name:=pcl_grasp_node")
ros_node_test(launch.node.Object.SegmentedObjectMatchesLibrary
              CASE Object.SegmentedObjectMatchesLibrary
              BACKGROUND "${PCL_GRASP_ROSLAUNCH} pcl_grasp_ros pcl_grasp.launch name:=pcl_grasp_node points:=/points mode:=object up:=[0,-1,0] required:=true")
ros_node_test(launch.nodelet.Scene.OrganizedFrameMatchesLibrary
              CASE Scene.OrganizedFrameMatchesLibrary
              BACKGROUND "${PCL_GRASP_ROSLAUNCH} pcl_grasp_ros pcl_grasp_nodelet.launch name:=pcl_grasp_node points:=/points required:=true 'launch_prefix:=${nodelet_prefix}'")

# A parameter the node cannot use stops it at once with the reason, exit status 1.
add_test(NAME ros.node.BadParameterStopsTheNode
         COMMAND ${session} --param /pcl_grasp_node/mode="sideways" --expect-status 1
                 --expect-output "/pcl_grasp_node/mode: expected scene or object, got 'sideways'"
                 -- ${node})
set_tests_properties(ros.node.BadParameterStopsTheNode PROPERTIES LABELS "ros;rosmaster" TIMEOUT 300)
