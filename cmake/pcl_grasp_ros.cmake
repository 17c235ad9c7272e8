# Finds Debian 12's ROS 1 (Noetic-era roscpp 1.15) for ros/ (docs/ros.md) and sets the option
# PCL_GRASP_BUILD_ROS: ON by default where everything below is found.
#
# Debian ships catkin-generated CMake configs, but those of tf2_ros, nodelet and rosbag load catkin
# itself (which calls enable_testing(), builds its own gtest, makes a devel/ folder and runs Python
# that must import catkin_pkg) and pluginlib's loads ament. So the libraries come from their
# pkg-config files (no side effects), and the three whose .pc files name a pluginlib.pc that Debian
# does not ship (nodelet, rosbag, class_loader) from find_path / find_library.
#
# Defines, when found: the imported target pcl_grasp_ros_deps::roscpp (roscpp, the message
# packages, tf2_ros), pcl_grasp_ros_deps::nodelet, pcl_grasp_ros_deps::rosbag, and the tools
# PCL_GRASP_ROS_PYTHON (Debian's python3: the one that imports genmsg and runs rosmaster),
# PCL_GRASP_GENCPP (gen_cpp.py), PCL_GRASP_GENCPP_TEMPLATES, the message folders
# PCL_GRASP_STD_MSGS_DIR and PCL_GRASP_GEOMETRY_MSGS_DIR, and the programs
# PCL_GRASP_ROSMASTER, PCL_GRASP_ROSBAG, PCL_GRASP_NODELET and PCL_GRASP_ROSLAUNCH.
set(_ros_missing "")

find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(PCL_GRASP_ROSCPP QUIET IMPORTED_TARGET GLOBAL
    roscpp rosgraph_msgs std_msgs geometry_msgs sensor_msgs visualization_msgs tf2_ros)
endif()
if(NOT PCL_GRASP_ROSCPP_FOUND)
  list(APPEND _ros_missing "roscpp/tf2_ros/messages (libroscpp-dev libtf2-ros-dev libsensor-msgs-dev libvisualization-msgs-dev)")
endif()

find_path(PCL_GRASP_NODELET_INCLUDE_DIR nodelet/nodelet.h)
find_path(PCL_GRASP_PLUGINLIB_INCLUDE_DIR pluginlib/class_list_macros.hpp PATH_SUFFIXES pluginlib)
find_path(PCL_GRASP_CLASS_LOADER_INCLUDE_DIR class_loader/class_loader.hpp PATH_SUFFIXES class_loader)
# class_loader's headers include these two ROS 2 utility libraries', kept in ament's nested folders.
find_path(PCL_GRASP_RCPPUTILS_INCLUDE_DIR rcpputils/shared_library.hpp PATH_SUFFIXES rcpputils)
find_path(PCL_GRASP_RCUTILS_INCLUDE_DIR rcutils/types.h PATH_SUFFIXES rcutils)
find_library(PCL_GRASP_RCPPUTILS_LIBRARY rcpputils)
find_library(PCL_GRASP_RCUTILS_LIBRARY rcutils)
# pluginlib's ClassLoader template (instantiated by rosbag::Bag) looks plugins up through these.
find_path(PCL_GRASP_AMENT_INDEX_INCLUDE_DIR ament_index_cpp/get_package_prefix.hpp
          PATH_SUFFIXES ament_index_cpp)
find_library(PCL_GRASP_AMENT_INDEX_LIBRARY ament_index_cpp)
find_library(PCL_GRASP_TINYXML2_LIBRARY tinyxml2)
find_library(PCL_GRASP_ROSLIB_LIBRARY roslib)
find_library(PCL_GRASP_NODELET_LIBRARY nodeletlib)
find_library(PCL_GRASP_CLASS_LOADER_LIBRARY class_loader)
if(NOT (PCL_GRASP_NODELET_INCLUDE_DIR AND PCL_GRASP_PLUGINLIB_INCLUDE_DIR AND
        PCL_GRASP_CLASS_LOADER_INCLUDE_DIR AND PCL_GRASP_NODELET_LIBRARY AND
        PCL_GRASP_CLASS_LOADER_LIBRARY AND PCL_GRASP_RCPPUTILS_INCLUDE_DIR AND
        PCL_GRASP_RCUTILS_INCLUDE_DIR AND PCL_GRASP_RCPPUTILS_LIBRARY AND PCL_GRASP_RCUTILS_LIBRARY
        AND PCL_GRASP_AMENT_INDEX_INCLUDE_DIR AND PCL_GRASP_AMENT_INDEX_LIBRARY AND
        PCL_GRASP_TINYXML2_LIBRARY AND PCL_GRASP_ROSLIB_LIBRARY))
  list(APPEND _ros_missing "nodelet (libnodeletlib-dev)")
endif()

find_path(PCL_GRASP_ROSBAG_INCLUDE_DIR rosbag/bag.h)
find_library(PCL_GRASP_ROSBAG_STORAGE_LIBRARY rosbag_storage)
find_path(PCL_GRASP_PCL_CONVERSIONS_INCLUDE_DIR pcl_conversions/pcl_conversions.h)
if(NOT (PCL_GRASP_ROSBAG_INCLUDE_DIR AND PCL_GRASP_ROSBAG_STORAGE_LIBRARY AND
        PCL_GRASP_PCL_CONVERSIONS_INCLUDE_DIR))
  list(APPEND _ros_missing "rosbag/pcl_conversions (librosbag-storage-dev libpcl-conversions-dev)")
endif()

# Debian's own python3: on a machine with another python3 first on PATH (pyenv) that one cannot
# import genmsg, and rosmaster's #! already names this one.
find_program(PCL_GRASP_ROS_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(PCL_GRASP_GENCPP gen_cpp.py PATHS /usr/lib/gencpp NO_DEFAULT_PATH)
find_path(PCL_GRASP_GENCPP_TEMPLATES msg.h.template PATHS /usr/share/gencpp NO_DEFAULT_PATH)
find_path(PCL_GRASP_STD_MSGS_DIR Header.msg PATHS /usr/share/std_msgs/msg NO_DEFAULT_PATH)
find_path(PCL_GRASP_GEOMETRY_MSGS_DIR Pose.msg PATHS /usr/share/geometry_msgs/msg NO_DEFAULT_PATH)
if(NOT (PCL_GRASP_ROS_PYTHON AND PCL_GRASP_GENCPP AND PCL_GRASP_GENCPP_TEMPLATES AND
        PCL_GRASP_STD_MSGS_DIR AND PCL_GRASP_GEOMETRY_MSGS_DIR))
  list(APPEND _ros_missing "message generation (python3-gencpp ros-std-msgs ros-geometry-msgs)")
endif()

find_program(PCL_GRASP_ROSMASTER rosmaster)
find_program(PCL_GRASP_ROSBAG rosbag)
find_program(PCL_GRASP_ROSLAUNCH roslaunch)
find_program(PCL_GRASP_NODELET nodelet PATHS /usr/lib/nodelet)
if(NOT (PCL_GRASP_ROSMASTER AND PCL_GRASP_ROSBAG AND PCL_GRASP_ROSLAUNCH AND PCL_GRASP_NODELET))
  list(APPEND _ros_missing "tools (python3-rosmaster python3-rosbag python3-roslaunch libnodeletlib-tools)")
endif()

if(_ros_missing)
  set(_ros_default OFF)
else()
  set(_ros_default ON)
endif()
option(PCL_GRASP_BUILD_ROS "Build the ROS 1 node, nodelet and their tests (ros/)" ${_ros_default})

if(PCL_GRASP_BUILD_ROS)
  if(_ros_missing)
    string(REPLACE ";" ", " _ros_missing_text "${_ros_missing}")
    message(FATAL_ERROR "PCL_GRASP_BUILD_ROS is ON but ROS 1 is incomplete; missing: "
                        "${_ros_missing_text} (scripts/setup installs them)")
  endif()
  add_library(pcl_grasp_ros_deps::roscpp ALIAS PkgConfig::PCL_GRASP_ROSCPP)
  # pluginlib (rosbag's encryption plugins and nodelets are loaded through it).
  add_library(pcl_grasp_ros_pluginlib_deps INTERFACE)
  target_include_directories(pcl_grasp_ros_pluginlib_deps SYSTEM INTERFACE
    ${PCL_GRASP_PLUGINLIB_INCLUDE_DIR} ${PCL_GRASP_CLASS_LOADER_INCLUDE_DIR}
    ${PCL_GRASP_RCPPUTILS_INCLUDE_DIR} ${PCL_GRASP_RCUTILS_INCLUDE_DIR}
    ${PCL_GRASP_AMENT_INDEX_INCLUDE_DIR})
  target_link_libraries(pcl_grasp_ros_pluginlib_deps INTERFACE
    ${PCL_GRASP_CLASS_LOADER_LIBRARY} ${PCL_GRASP_RCPPUTILS_LIBRARY} ${PCL_GRASP_RCUTILS_LIBRARY}
    ${PCL_GRASP_AMENT_INDEX_LIBRARY} ${PCL_GRASP_TINYXML2_LIBRARY} ${PCL_GRASP_ROSLIB_LIBRARY}
    PkgConfig::PCL_GRASP_ROSCPP)
  add_library(pcl_grasp_ros_nodelet_deps INTERFACE)
  target_include_directories(pcl_grasp_ros_nodelet_deps SYSTEM INTERFACE
    ${PCL_GRASP_NODELET_INCLUDE_DIR})
  target_link_libraries(pcl_grasp_ros_nodelet_deps INTERFACE
    ${PCL_GRASP_NODELET_LIBRARY} pcl_grasp_ros_pluginlib_deps)
  add_library(pcl_grasp_ros_deps::nodelet ALIAS pcl_grasp_ros_nodelet_deps)
  add_library(pcl_grasp_ros_rosbag_deps INTERFACE)
  target_include_directories(pcl_grasp_ros_rosbag_deps SYSTEM INTERFACE
    ${PCL_GRASP_ROSBAG_INCLUDE_DIR} ${PCL_GRASP_PCL_CONVERSIONS_INCLUDE_DIR})
  target_link_libraries(pcl_grasp_ros_rosbag_deps INTERFACE
    ${PCL_GRASP_ROSBAG_STORAGE_LIBRARY} pcl_grasp_ros_pluginlib_deps)
  add_library(pcl_grasp_ros_deps::rosbag ALIAS pcl_grasp_ros_rosbag_deps)
  message(STATUS "pcl_grasp: ROS 1 found (roscpp ${PCL_GRASP_ROSCPP_roscpp_VERSION}): building ros/")
elseif(_ros_missing)
  string(REPLACE ";" ", " _ros_missing_text "${_ros_missing}")
  message(STATUS "pcl_grasp: PCL_GRASP_BUILD_ROS OFF: ROS 1 not found (missing ${_ros_missing_text})")
else()
  message(STATUS "pcl_grasp: PCL_GRASP_BUILD_ROS OFF (ROS 1 found, not built)")
endif()
