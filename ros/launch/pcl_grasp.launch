<!-- pcl_grasp_node on a camera's point clouds (docs/ros.md).
     roslaunch pcl_grasp_ros pcl_grasp.launch points:=/camera/depth_registered/points
     Results on <name>'s topics objects, grasps and markers (in the node's namespace). -->
<launch>
  <!-- The camera's PointCloud2 topic (XYZ or XYZRGB, organized or not). -->
  <arg name="points" default="/camera/depth_registered/points"/>
  <arg name="name" default="pcl_grasp"/>
  <!-- scene: a whole frame (table and objects); object: a pre-segmented cloud of one object. -->
  <arg name="mode" default="scene"/>
  <!-- Empty: the shipped models/default/pipeline.yaml and its bundle. -->
  <arg name="config" default=""/>
  <arg name="model" default=""/>
  <!-- A robot frame to publish the results in (tf2, at each cloud's stamp); empty: the cloud's. -->
  <arg name="target_frame" default=""/>
  <!-- The camera's frame when the clouds come in another; empty: the cloud's frame is the camera's. -->
  <arg name="camera_frame" default=""/>
  <!-- Up in the cloud's frame (or in up_frame), e.g. "[0, -1, 0]"; empty: the configuration's
       (scene) or -Y (object), or +Z of up_frame when that is set. -->
  <arg name="up" default=""/>
  <!-- A frame whose +Z (or up) is up, e.g. base_link: turned into each cloud's frame with tf2. -->
  <arg name="up_frame" default=""/>
  <!-- 1: only the latest cloud waits while one is processed; more to process every cloud of a bag. -->
  <arg name="queue_size" default="1"/>
  <arg name="output" default="screen"/>
  <!-- true: roslaunch stops when the node does (a test wants that). -->
  <arg name="required" default="false"/>

  <node pkg="pcl_grasp_ros" type="pcl_grasp_node" name="$(arg name)" output="$(arg output)"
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
