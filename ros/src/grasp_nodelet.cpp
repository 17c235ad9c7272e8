// GraspNode as a nodelet (pcl_grasp_ros/GraspNodelet): in a camera driver's nodelet manager the
// clouds arrive as shared pointers, without serialisation or copy.
#include <pcl_grasp_ros/grasp_node.h>

#include <pcl_grasp/core/errors.h>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>

namespace pcl_grasp_ros
{
class GraspNodelet : public nodelet::Nodelet
{
private:
  void
  onInit() override
  {
    try {
      node_ = std::make_unique<GraspNode>(getNodeHandle(), getPrivateNodeHandle());
    }
    catch (const pcl_grasp::Error& e) {
      NODELET_FATAL("%s", e.what());
      throw;
    }
  }

  std::unique_ptr<GraspNode> node_;
};

}  // namespace pcl_grasp_ros

PLUGINLIB_EXPORT_CLASS(pcl_grasp_ros::GraspNodelet, nodelet::Nodelet)
