// pcl_grasp_node: camera point clouds in, object classes and grasp poses out (docs/ros.md).
#include <pcl_grasp_ros/grasp_node.h>

#include <pcl_grasp/core/errors.h>

#include <ros/ros.h>

int
main(int argc, char** argv)
{
  ros::init(argc, argv, "pcl_grasp_node");
  ros::NodeHandle node;
  ros::NodeHandle private_node("~");
  try {
    pcl_grasp_ros::GraspNode grasp_node(node, private_node);
    ros::spin();
  }
  catch (const pcl_grasp::Error& e) {
    // A parameter, configuration or model that cannot work: say so once and stop, rather than
    // run and drop every cloud.
    ROS_FATAL("%s: %s", ros::this_node::getName().c_str(), e.what());
    return 1;
  }
  return 0;
}
