<!-- GraspNodelet in a nodelet manager (docs/ros.md): in the camera driver's own manager the clouds
     arrive without serialisation or copy.
     roslaunch pcl_grasp_ros pcl_grasp_nodelet.launch manager:=camera/camera_nodelet_manager \
         start_manager:=false points:=/camera/depth_registered/points -->
<launch>
  <arg name="manager" default="pcl_grasp_manager"/>
  <!-- false: load into a manager that already runs (the camera driver's). -->
  <arg name="start_manager" default="true"/>
  <arg name="points" default="/camera/depth_registered/points"/>
  <arg name="name" default="pcl_grasp"/>
  <arg name="mode" default="scene"/>
  <arg name="config" default=""/>
  <arg name="model" default=""/>
  <arg name="target_frame" default=""/>
  <arg name="camera_frame" default=""/>
  <arg name="up" default=""/>
  <arg name="up_frame" default=""/>
  <arg name="queue_size" default="1"/>
  <arg name="output" default="screen"/>
  <!-- true: roslaunch stops when the node does (a test wants that). -->
  <arg name="required" default="false"/>
  <!-- Put before the manager's command line, e.g. "valgrind" or "env LD_PRELOAD=lib.so". -->
  <arg name="launch_prefix" default=""/>

  <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager"
        output="$(arg output)" required="$(arg required)" launch-prefix="$(arg launch_prefix)"/>
  <node pkg="nodelet" type="nodelet" name="$(arg name)"
        args="load pcl_grasp_ros/GraspNodelet $(arg manager)" output="$(arg output)"
        required="$(arg required)">
    <remap from="points" to="$(arg points)"/>
    <param name="mode" value="$(arg mode)"/>
    <param name="config" value="$(arg config)" if="$(eval config != '')"/>
    <param name="model" value="$(arg model)" if="$(eval model != '')"/>
    <param name="target_frame" value="$(arg target_frame)"/>
    <param name="camera_frame" value="$(arg camera_frame)"/>
    <rosparam param="up" subst_value="true" if="$(eval up != '')">$(arg up)</rosparam>
    <param name="up_frame" value="$(arg up_frame)"/>
    <param name="queue_size" value="$(arg queue_size)"/>
  </node>
</launch>
