# The ROS 1 integration (docs/ros.md): the messages, pcl_grasp_node, the same as a nodelet, and the
# tools that drive them. Built with the project's own CMake (cmake/pcl_grasp_ros.cmake says why not
# catkin's); the build folder <build>/ros/ is laid out as ROS packages, so that with
# ROS_PACKAGE_PATH=<build>/ros rospack, roslaunch and pluginlib find them where they are built:
#   <build>/ros/include/pcl_grasp_msgs/*.h        the generated message headers
#   <build>/ros/pcl_grasp_msgs/                   its manifest and .msg files
#   <build>/ros/pcl_grasp_ros/                    manifest, nodelet_plugins.xml, launch/,
#                                                 pcl_grasp_node (a link to <build>/bin's),
#                                                 lib/libpcl_grasp_nodelet.so
set(PCL_GRASP_ROS_OUTPUT_DIR ${PROJECT_BINARY_DIR}/ros)
set(PCL_GRASP_ROS_PACKAGE_DIR ${PCL_GRASP_ROS_OUTPUT_DIR}/pcl_grasp_ros)

add_subdirectory(pcl_grasp_msgs)

# Everything the node and the nodelet share; the tests and tools link it too.
add_library(pcl_grasp_ros STATIC
  src/cloud_message_reader.cpp
  src/error_throttle.cpp
  src/grasp_markers.cpp
  src/grasp_node.cpp
  src/grasp_node_parameters.cpp
  src/object_grasp_messages.cpp)
target_include_directories(pcl_grasp_ros PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pcl_grasp_ros PUBLIC pcl_grasp pcl_grasp_msgs pcl_grasp_ros_deps::roscpp)
target_compile_options(pcl_grasp_ros PRIVATE -Wall -Wextra)

add_executable(pcl_grasp_node src/pcl_grasp_node.cpp)
target_link_libraries(pcl_grasp_node PRIVATE pcl_grasp_ros)
target_compile_options(pcl_grasp_node PRIVATE -Wall -Wextra)
set_target_properties(pcl_grasp_node PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

add_library(pcl_grasp_nodelet MODULE src/grasp_nodelet.cpp)
target_link_libraries(pcl_grasp_nodelet PRIVATE pcl_grasp_ros pcl_grasp_ros_deps::nodelet)
target_compile_options(pcl_grasp_nodelet PRIVATE -Wall -Wextra)
set_target_properties(pcl_grasp_nodelet PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${PCL_GRASP_ROS_PACKAGE_DIR}/lib)

# The package folder in the build tree.
configure_file(package.xml ${PCL_GRASP_ROS_PACKAGE_DIR}/package.xml COPYONLY)
configure_file(nodelet_plugins.xml ${PCL_GRASP_ROS_PACKAGE_DIR}/nodelet_plugins.xml COPYONLY)
file(GLOB launch_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/launch/*.launch)
foreach(launch ${launch_files})
  get_filename_component(name ${launch} NAME)
  configure_file(${launch} ${PCL_GRASP_ROS_PACKAGE_DIR}/launch/${name} COPYONLY)
endforeach()
file(MAKE_DIRECTORY ${PCL_GRASP_ROS_PACKAGE_DIR})
file(CREATE_LINK ${PROJECT_BINARY_DIR}/bin/pcl_grasp_node ${PCL_GRASP_ROS_PACKAGE_DIR}/pcl_grasp_node
     SYMBOLIC)

# Tools: the latency benchmark (docs/ros.md) and the marker snapshot it can write.
add_executable(pcl_grasp_ros_latency tools/pcl_grasp_ros_latency.cpp tools/marker_snapshot.cpp)
target_link_libraries(pcl_grasp_ros_latency PRIVATE pcl_grasp_ros pcl_grasp_ros_deps::rosbag)
# It publishes the tests' synthetic frame (test/ros/ros_test_frames.h) and talks to the node as
# their client does (test/ros/node_connection.h).
target_include_directories(pcl_grasp_ros_latency PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tools
                           ${PROJECT_SOURCE_DIR}/test/support ${PROJECT_SOURCE_DIR}/test/ros)
target_compile_options(pcl_grasp_ros_latency PRIVATE -Wall -Wextra)
set_target_properties(pcl_grasp_ros_latency PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

add_custom_target(pcl_grasp_ros_all DEPENDS pcl_grasp_node pcl_grasp_nodelet pcl_grasp_ros_latency)

install(TARGETS pcl_grasp_node RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# pluginlib looks for a plugin library in <each CMAKE_PREFIX_PATH entry>/lib.
install(TARGETS pcl_grasp_nodelet LIBRARY DESTINATION lib)
install(FILES package.xml nodelet_plugins.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/pcl_grasp_ros)
install(FILES ${launch_files} DESTINATION ${CMAKE_INSTALL_DATADIR}/pcl_grasp_ros/launch)
install(DIRECTORY ${PCL_GRASP_ROS_OUTPUT_DIR}/include/pcl_grasp_msgs
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY pcl_grasp_msgs/msg DESTINATION ${CMAKE_INSTALL_DATADIR}/pcl_grasp_msgs)
install(FILES pcl_grasp_msgs/package.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/pcl_grasp_msgs)
