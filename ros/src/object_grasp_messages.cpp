#include <pcl_grasp_ros/object_grasp_messages.h>

#include <cmath>
#include <limits>

namespace pcl_grasp_ros
{
namespace
{
Eigen::Vector3d
pointVector(const geometry_msgs::Point& p)
{
  return Eigen::Vector3d(p.x, p.y, p.z);
}

geometry_msgs::Vector3
sizeMessage(const Eigen::Vector3f& half_extents)
{
  geometry_msgs::Vector3 out;
  out.x = 2.0 * half_extents.x();
  out.y = 2.0 * half_extents.y();
  out.z = 2.0 * half_extents.z();
  return out;
}

geometry_msgs::Pose
isometryPose(const Eigen::Isometry3d& transform)
{
  geometry_msgs::Pose out;
  out.position = pointMessage(transform.translation());
  const Eigen::Quaterniond q(transform.linear());
  out.orientation.x = q.x();
  out.orientation.y = q.y();
  out.orientation.z = q.z();
  out.orientation.w = q.w();
  return out;
}

void
setClassification(pcl_grasp_msgs::ObjectGrasp& object, const pcl_grasp::PipelineResult& result)
{
  object.object_class = result.label;
  object.rejected = result.rejected;
  object.labels = result.classes;
  object.margins = result.margins;
  object.probabilities = result.probabilities;
  object.warnings = result.warnings;
  object.filtered_points = static_cast<std::uint32_t>(result.filtered_points);
}

void
setGrasp(pcl_grasp_msgs::ObjectGrasp& object, const pcl_grasp::Grasp& grasp, bool has_grasp)
{
  object.has_grasp = has_grasp;
  object.grasp_pose.orientation.w = 1.0;
  if (!has_grasp)
    return;
  object.grasp_pose = graspPose(grasp);
  object.width = grasp.width;
  object.score = grasp.score;
  object.strategy = grasp.strategy;
  object.feasible = grasp.feasible;
}

void
setBox(pcl_grasp_msgs::ObjectGrasp& object, const pcl_grasp::OrientedBox& box)
{
  object.box_pose = poseMessage(box.centre, box.rotation);
  object.box_size = sizeMessage(box.half_extents);
}
}  // namespace

geometry_msgs::Point
pointMessage(const Eigen::Vector3d& p)
{
  geometry_msgs::Point out;
  out.x = p.x();
  out.y = p.y();
  out.z = p.z();
  return out;
}

geometry_msgs::Pose
poseMessage(const Eigen::Vector3f& position, const Eigen::Matrix3f& rotation)
{
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.linear() = rotation.cast<double>();
  transform.translation() = position.cast<double>();
  return isometryPose(transform);
}

geometry_msgs::Pose
graspPose(const pcl_grasp::Grasp& grasp)
{
  return poseMessage(grasp.position, grasp.frame);
}

Eigen::Isometry3d
poseTransform(const geometry_msgs::Pose& pose)
{
  Eigen::Quaterniond q(pose.orientation.w, pose.orientation.x, pose.orientation.y,
                       pose.orientation.z);
  q.normalize();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = q.toRotationMatrix();
  out.translation() = pointVector(pose.position);
  return out;
}

pcl_grasp_msgs::ObjectGraspArray
sceneMessage(const pcl_grasp::SceneResult& result, const std_msgs::Header& header)
{
  pcl_grasp_msgs::ObjectGraspArray out;
  out.header = header;
  out.table_found = result.table.found;
  for (int i = 0; i < 4; ++i)
    out.table_coefficients[i] = result.table.found ? result.table.coefficients[i] : 0.0;
  out.warnings = result.warnings;
  out.pipeline_ms = result.timing("total");
  out.objects.reserve(result.objects.size());
  for (const auto& scene_object : result.objects) {
    pcl_grasp_msgs::ObjectGrasp object;
    object.id = scene_object.id;
    if (scene_object.classified)
      setClassification(object, scene_object.result);
    else
      object.error = scene_object.error;
    setGrasp(object, scene_object.grasp, scene_object.has_grasp);
    object.centroid = pointMessage(scene_object.segment.centroid.cast<double>());
    setBox(object, scene_object.segment.box);
    object.points = static_cast<std::uint32_t>(scene_object.segment.indices.size());
    out.objects.push_back(std::move(object));
  }
  return out;
}

pcl_grasp::OrientedBox
alignedBoundingBox(const pcl_grasp::PipelineResult& result)
{
  pcl_grasp::OrientedBox box;
  if (!result.aligned_cloud || result.aligned_cloud->empty())
    return box;
  Eigen::Vector3f low = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  Eigen::Vector3f high = -low;
  for (const auto& p : *result.aligned_cloud) {
    const Eigen::Vector3f q = p.getVector3fMap();
    if (!q.allFinite())
      continue;
    low = low.cwiseMin(q);
    high = high.cwiseMax(q);
  }
  if (!(low.array() <= high.array()).all())
    return box;
  const Eigen::Affine3f to_input = result.input_to_aligned.inverse(Eigen::Isometry);
  box.centre = to_input * (0.5f * (low + high));
  box.rotation = to_input.linear();
  box.half_extents = 0.5f * (high - low);
  return box;
}

pcl_grasp_msgs::ObjectGraspArray
objectMessage(const pcl_grasp::PipelineResult& result, const pcl::PointCloud<pcl::PointXYZ>& cloud,
              const std_msgs::Header& header)
{
  pcl_grasp_msgs::ObjectGraspArray out;
  out.header = header;
  out.table_found = false;
  out.pipeline_ms = result.timing("total");
  pcl_grasp_msgs::ObjectGrasp object;
  object.id = 0;
  setClassification(object, result);
  setGrasp(object, result.grasp, result.has_grasp);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::size_t finite = 0;
  for (const auto& p : cloud) {
    const Eigen::Vector3f q = p.getVector3fMap();
    if (q.allFinite()) {
      sum += q.cast<double>();
      ++finite;
    }
  }
  object.centroid = pointMessage(finite ? Eigen::Vector3d(sum / static_cast<double>(finite))
                                        : Eigen::Vector3d::Zero());
  setBox(object, alignedBoundingBox(result));
  object.points = static_cast<std::uint32_t>(finite);
  out.objects.push_back(std::move(object));
  return out;
}

geometry_msgs::PoseArray
graspPoses(const pcl_grasp_msgs::ObjectGraspArray& objects)
{
  geometry_msgs::PoseArray out;
  out.header = objects.header;
  for (const auto& object : objects.objects)
    if (object.has_grasp && object.feasible)
      out.poses.push_back(object.grasp_pose);
  return out;
}

void
transformObjects(pcl_grasp_msgs::ObjectGraspArray& objects, const Eigen::Isometry3d& transform,
                 const std::string& target_frame)
{
  for (auto& object : objects.objects) {
    if (object.has_grasp)
      object.grasp_pose = isometryPose(transform * poseTransform(object.grasp_pose));
    object.box_pose = isometryPose(transform * poseTransform(object.box_pose));
    object.centroid = pointMessage(transform * pointVector(object.centroid));
  }
  if (objects.table_found) {
    // A plane n.p + d = 0 maps to (R n).q + d - (R n).t = 0 under q = R p + t.
    const Eigen::Vector3d normal(objects.table_coefficients[0], objects.table_coefficients[1],
                                 objects.table_coefficients[2]);
    const Eigen::Vector3d mapped = transform.linear() * normal;
    const double d = objects.table_coefficients[3] - mapped.dot(transform.translation());
    for (int i = 0; i < 3; ++i)
      objects.table_coefficients[i] = mapped[i];
    objects.table_coefficients[3] = d;
  }
  objects.header.frame_id = target_frame;
}

}  // namespace pcl_grasp_ros
