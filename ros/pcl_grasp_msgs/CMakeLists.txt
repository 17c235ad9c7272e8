# pcl_grasp_msgs: the node's messages, as C++ headers written by Debian's gencpp (the generator
# catkin's generate_messages() runs), called directly: catkin's macros need a catkin workspace.
# The headers go to <build>/ros/include/pcl_grasp_msgs/; the target pcl_grasp_msgs carries the
# include folder and makes its users wait for the generation.
set(messages ObjectGrasp ObjectGraspArray)
set(output_dir ${PCL_GRASP_ROS_OUTPUT_DIR}/include/pcl_grasp_msgs)
set(msg_dir ${CMAKE_CURRENT_SOURCE_DIR}/msg)
set(headers "")
foreach(message ${messages})
  # A message's header depends on the definitions it embeds (their MD5 sums are part of it).
  add_custom_command(OUTPUT ${output_dir}/${message}.h
    COMMAND ${PCL_GRASP_ROS_PYTHON} ${PCL_GRASP_GENCPP} ${msg_dir}/${message}.msg
            -Ipcl_grasp_msgs:${msg_dir} -Istd_msgs:${PCL_GRASP_STD_MSGS_DIR}
            -Igeometry_msgs:${PCL_GRASP_GEOMETRY_MSGS_DIR}
            -p pcl_grasp_msgs -o ${output_dir} -e ${PCL_GRASP_GENCPP_TEMPLATES}
    DEPENDS ${msg_dir}/${message}.msg ${msg_dir}/ObjectGrasp.msg
            ${PCL_GRASP_GENCPP_TEMPLATES}/msg.h.template
    COMMENT "gencpp: pcl_grasp_msgs/${message}"
    VERBATIM)
  list(APPEND headers ${output_dir}/${message}.h)
endforeach()
add_custom_target(pcl_grasp_msgs_headers DEPENDS ${headers})
add_library(pcl_grasp_msgs INTERFACE)
target_include_directories(pcl_grasp_msgs SYSTEM INTERFACE ${PCL_GRASP_ROS_OUTPUT_DIR}/include)
target_link_libraries(pcl_grasp_msgs INTERFACE pcl_grasp_ros_deps::roscpp)
add_dependencies(pcl_grasp_msgs pcl_grasp_msgs_headers)
# The definitions next to the package manifest, where rosbag and rospack look for them.
configure_file(package.xml ${PCL_GRASP_ROS_OUTPUT_DIR}/pcl_grasp_msgs/package.xml COPYONLY)
foreach(message ${messages})
  configure_file(msg/${message}.msg ${PCL_GRASP_ROS_OUTPUT_DIR}/pcl_grasp_msgs/msg/${message}.msg
                 COPYONLY)
endforeach()
