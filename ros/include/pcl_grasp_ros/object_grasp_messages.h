#pragma once

#include <pcl_grasp/core/oriented_box.h>
#include <pcl_grasp/grasping/grasp.h>
#include <pcl_grasp/pipeline/pipeline_result.h>
#include <pcl_grasp/pipeline/scene_result.h>

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/PoseArray.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl_grasp_msgs/ObjectGraspArray.h>
#include <std_msgs/Header.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace pcl_grasp_ros
{
/** A point message of p. */
geometry_msgs::Point
pointMessage(const Eigen::Vector3d& p);

/** The pose whose position is position and whose orientation's axes are rotation's columns (a
 * proper rotation; it is re-orthonormalised through the quaternion). */
geometry_msgs::Pose
poseMessage(const Eigen::Vector3f& position, const Eigen::Matrix3f& rotation);

/** A grasp as a pose: x = approach, y = closing, z = approach x closing (Grasp::frame). */
geometry_msgs::Pose
graspPose(const pcl_grasp::Grasp& grasp);

/** A pose as a rigid transform (the quaternion normalised). */
Eigen::Isometry3d
poseTransform(const geometry_msgs::Pose& pose);

/** The objects of a whole frame (ScenePipeline::run), everything in the frame's (cloud's)
 * coordinates: ids, classes, margins, grasps, centroids, boxes (z = the table's normal), the
 * table's coefficients and the frame's warnings. pipeline_ms is the result's "total". */
pcl_grasp_msgs::ObjectGraspArray
sceneMessage(const pcl_grasp::SceneResult& result, const std_msgs::Header& header);

/** The one object of a pre-segmented cloud (Pipeline::run on it): id 0, its class and grasp, its
 * centroid (the mean of the cloud's finite points) and its box (that of the points the
 * classifier saw, upright: z = the result's up); table_found false. */
pcl_grasp_msgs::ObjectGraspArray
objectMessage(const pcl_grasp::PipelineResult& result, const pcl::PointCloud<pcl::PointXYZ>& cloud,
              const std_msgs::Header& header);

/** The box of the points the pipeline saw (result.aligned_cloud, bounding box in the aligned
 * frame), mapped back to the input frame; a zero box at the origin when there are none. */
pcl_grasp::OrientedBox
alignedBoundingBox(const pcl_grasp::PipelineResult& result);

/** The feasible grasps (has_grasp and feasible), in the objects' order: what a motion planner may
 * try as they are. The objects message has every grasp, infeasible ones included, and says whose
 * each is. */
geometry_msgs::PoseArray
graspPoses(const pcl_grasp_msgs::ObjectGraspArray& objects);

/** Every pose, point and the table plane of the message mapped by transform (from the message's
 * frame to target_frame), and the header's frame_id set to target_frame. */
void
transformObjects(pcl_grasp_msgs::ObjectGraspArray& objects, const Eigen::Isometry3d& transform,
                 const std::string& target_frame);

}  // namespace pcl_grasp_ros
