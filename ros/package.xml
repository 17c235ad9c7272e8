<?xml version="1.0"?>
<!-- The manifest rospack, roslaunch and pluginlib read; the build is the project's own CMake
     (docs/ros.md), which copies this file next to the built node and nodelet library. -->
<package format="2">
  <name>pcl_grasp_ros</name>
  <version>0.1.0</version>
  <description>pcl_grasp_node and GraspNodelet: object classes and grasp poses from point clouds.</description>
  <maintainer email="maintainers@pcl-grasp.invalid">pcl_grasp maintainers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>pcl_grasp_msgs</depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
