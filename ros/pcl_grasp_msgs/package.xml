<?xml version="1.0"?>
<package format="2">
  <name>pcl_grasp_msgs</name>
  <version>0.1.0</version>
  <description>Object classes and grasp poses found by pcl_grasp_node.</description>
  <maintainer email="maintainers@pcl-grasp.invalid">pcl_grasp maintainers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
</package>
