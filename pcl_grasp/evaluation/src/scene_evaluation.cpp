#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/evaluation/scene_evaluation.h>
#include <pcl_grasp/segmentation/tabletop_object_extraction.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

namespace pcl_grasp
{
namespace
{
/** The least-squares plane of the points, its normal towards the sensor. */
Eigen::Vector4f
fitPlane(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& sensor)
{
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points)
    mean += p.cast<double>();
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const auto& p : points) {
    const Eigen::Vector3d d = p.cast<double>() - mean;
    covariance += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  Eigen::Vector3d n = solver.eigenvectors().col(0);
  double d = -n.dot(mean);
  if (n.dot(sensor.cast<double>()) + d < 0.0) {
    n = -n;
    d = -d;
  }
  return Eigen::Vector4d(n.x(), n.y(), n.z(), d).cast<float>();
}
}  // namespace

ObservedFrame
observe(const SceneResult& result)
{
  ObservedFrame frame;
  frame.table_found = result.table.found;
  frame.table = result.table.coefficients;
  frame.timings_ms = result.timings_ms;
  for (const auto& object : result.objects) {
    ObservedObject o;
    o.indices = object.segment.indices;
    o.classified = object.classified;
    o.label = object.classified ? object.result.label : std::string();
    o.has_grasp = object.has_grasp;
    o.grasp = object.grasp;
    frame.objects.push_back(std::move(o));
  }
  return frame;
}

FrameEvaluation
evaluateSceneFrame(const pcl::PointCloud<pcl::PointXYZRGBA>& cloud,
                   const std::vector<std::uint32_t>& labels, const ObservedFrame& observed,
                   const std::map<int, SceneObjectTruth>& truth,
                   const SceneEvaluationParameters& parameters)
{
  if (labels.size() != cloud.size())
    throw InputError("evaluateSceneFrame: " + std::to_string(labels.size()) + " labels for " +
                     std::to_string(cloud.size()) + " points");
  FrameEvaluation frame;
  frame.table_found = observed.table_found;
  frame.timings_ms = observed.timings_ms;
  frame.clusters = observed.objects.size();

  std::vector<Eigen::Vector3f> table_points;
  std::map<int, std::vector<int>> members;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f p = cloud[i].getVector3fMap();
    if (!p.allFinite())
      continue;
    if (labels[i] >= 1 && labels[i] <= 9)
      table_points.push_back(p);
    else if (labels[i] >= 10)
      members[static_cast<int>(labels[i] / 10)].push_back(static_cast<int>(i));
  }
  if (table_points.size() < 3)
    throw InputError("evaluateSceneFrame: the frame has no labelled table points");
  frame.labelled_table_points = table_points.size();
  const Eigen::Vector3f sensor = cloud.sensor_origin_.head<3>();
  const Eigen::Vector4f plane = fitPlane(table_points, sensor);
  if (observed.table_found) {
    // In doubles, and by the cross product's norm: acos of a float dot product near 1 cannot
    // tell 0.01 degrees from 0.
    const Eigen::Vector3d a = plane.head<3>().cast<double>().normalized();
    const Eigen::Vector3d b = observed.table.head<3>().cast<double>().normalized();
    frame.normal_error_deg = std::atan2(a.cross(b).norm(), std::abs(a.dot(b))) * 180.0 / M_PI;
  }

  // Which cluster each point went to.
  std::vector<int> cluster_of(cloud.size(), -1);
  for (std::size_t c = 0; c < observed.objects.size(); ++c)
    for (const auto i : observed.objects[c].indices) {
      if (i < 0 || static_cast<std::size_t>(i) >= cloud.size())
        throw InputError("evaluateSceneFrame: object " + std::to_string(c) + " has index " +
                         std::to_string(i) + " outside the frame's " +
                         std::to_string(cloud.size()) + " points");
      cluster_of[i] = static_cast<int>(c);
    }

  // The labelled scene the grasps are checked against.
  auto check = std::make_shared<SceneCollisionCheck>(parameters.collision);
  check->setGripper(parameters.gripper);
  {
    auto points = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    std::vector<int> owners;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const Eigen::Vector3f p = cloud[i].getVector3fMap();
      if (!p.allFinite() || (labels[i] >= 1 && labels[i] <= 9))
        continue;
      const float h = plane.head<3>().dot(p) + plane[3];
      if (labels[i] == 0 &&
          !(h > parameters.obstacle_min_height_m && h <= parameters.obstacle_max_height_m))
        continue;
      pcl::PointXYZ q;
      q.getVector3fMap() = p;
      points->push_back(q);
      owners.push_back(labels[i] >= 10 ? static_cast<int>(labels[i] / 10) : -1);
    }
    check->setObstacles(points, owners);
    check->setSupportPlane(plane);
  }

  std::vector<int> best_of_cluster(observed.objects.size(), 0);
  for (const auto& [id, indices] : members) {
    ObjectEvaluation object;
    object.id = id;
    object.points = indices.size();
    const auto found_truth = truth.find(id);
    if (found_truth != truth.end())
      object.truth = found_truth->second;
    std::map<int, std::size_t> shared;
    for (const int i : indices)
      if (cluster_of[i] >= 0)
        ++shared[cluster_of[i]];
    std::size_t most = 0;
    int most_cluster = -1;
    std::size_t tenth_holders = 0;
    for (const auto& [c, count] : shared) {
      const double iou = static_cast<double>(count) /
                         static_cast<double>(indices.size() + observed.objects[c].indices.size() -
                                             count);
      if (iou > object.iou) {
        object.iou = iou;
        object.cluster = c;
      }
      if (count > most) {
        most = count;
        most_cluster = c;
      }
      if (count * 10 >= indices.size())
        ++tenth_holders;
    }
    if (object.cluster >= 0 && object.iou >= parameters.found_iou)
      object.outcome = "found";
    else if (most * 2 >= indices.size())
      object.outcome = "merged";
    else if (tenth_holders >= 2)
      object.outcome = "split";
    else
      object.outcome = "missed";
    if (object.outcome == "merged" || object.outcome == "found") {
      // Whose points share the cluster that holds most of this one (a tenth of it or more).
      const int c = object.outcome == "found" ? object.cluster : most_cluster;
      std::map<int, std::size_t> owners;
      for (const auto i : observed.objects[c].indices)
        if (labels[i] >= 10 && static_cast<int>(labels[i] / 10) != id)
          ++owners[static_cast<int>(labels[i] / 10)];
      for (const auto& [other, count] : owners)
        if (count * 10 >= observed.objects[c].indices.size())
          object.merged_with.push_back(other);
      if (object.outcome == "merged")
        object.cluster = c;
    }
    if (object.cluster >= 0)
      ++best_of_cluster[object.cluster];
    if (object.outcome == "found") {
      const ObservedObject& o = observed.objects[object.cluster];
      object.predicted = o.classified ? o.label : std::string();
      object.grasp_planned = o.has_grasp;
      object.grasp_feasible = o.has_grasp && o.grasp.feasible;
      if (o.has_grasp) {
        const SceneCollision hit = check->check(o.grasp, Eigen::Isometry3f::Identity(), id);
        object.grasp_clear = !hit.collides;
        object.grasp_problem = hit.collides ? hit.describe() : std::string();
      }
    }
    frame.objects.push_back(std::move(object));
  }
  for (const int count : best_of_cluster)
    frame.unmatched_clusters += count == 0;

  // Touching: labelled points of two objects closer than touch_distance_m.
  std::map<int, std::vector<Eigen::Vector3f>> points_of;
  for (const auto& [id, indices] : members)
    for (const int i : indices)
      points_of[id].push_back(cloud[i].getVector3fMap());
  for (auto& a : frame.objects)
    for (const auto& b : frame.objects)
      if (a.id != b.id && tabletop_detail::closerThan(points_of[a.id], points_of[b.id],
                                                      parameters.touch_distance_m)) {
        a.apart = false;
        a.touching.push_back(b.id);
      }
  return frame;
}

SceneEvaluationSummary
summarize(const std::vector<FrameEvaluation>& frames)
{
  SceneEvaluationSummary s;
  for (const auto& frame : frames) {
    ++s.frames;
    if (frame.table_found) {
      ++s.tables_found;
      s.max_normal_error_deg = std::max(s.max_normal_error_deg, frame.normal_error_deg);
    }
    for (const auto& entry : frame.timings_ms)
      if (entry.first == "total")
        s.total_ms.push_back(entry.second);
    for (const auto& o : frame.objects) {
      ++s.objects;
      const bool found = o.outcome == "found";
      if (o.apart) {
        ++s.apart;
        s.apart_found += found;
        s.apart_merged += o.outcome == "merged";
        s.apart_split += o.outcome == "split";
        s.apart_missed += o.outcome == "missed";
      }
      else {
        ++s.touching;
        s.touching_found += found;
        s.touching_merged += o.outcome == "merged";
        s.touching_split += o.outcome == "split";
        s.touching_missed += o.outcome == "missed";
      }
      if (!found)
        continue;
      const std::string& label = o.truth.label;
      if (label == "mug_hidden_handle") {
        ++s.hidden_handle_found;
        ++s.hidden_handle_predicted[o.predicted.empty() ? "none" : o.predicted];
      }
      else if (label == "bottle" || label == "plate" || label == "mug") {
        ++s.labelled_found;
        s.labelled_correct += o.predicted == label;
        if (!o.truth.ambiguous && !o.truth.occluded) {
          ++s.clean_found;
          s.clean_correct += o.predicted == label;
        }
      }
      s.grasps_planned += o.grasp_planned;
      s.grasps_feasible += o.grasp_feasible;
      s.grasps_feasible_clear += o.grasp_feasible && o.grasp_clear;
    }
  }
  return s;
}

}  // namespace pcl_grasp
