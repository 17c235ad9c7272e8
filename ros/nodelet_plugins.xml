<library path="lib/libpcl_grasp_nodelet">
  <class name="pcl_grasp_ros/GraspNodelet" type="pcl_grasp_ros::GraspNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Object classes and grasp poses from point clouds (pcl_grasp_node as a nodelet).</description>
  </class>
</library>
