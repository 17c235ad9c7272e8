#pragma once

#include <pcl_grasp/grasping/grasp.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace pcl_grasp
{
/** What Pipeline::run found for one cloud. */
struct PipelineResult
{
  /** One of classes, or "unknown" if rejected. */
  std::string label;
  /** The classifier's classes, the order of margins and probabilities. */
  std::vector<std::string> classes;
  std::vector<double> margins;
  /** Empty unless the bundle was trained with probabilities. */
  std::vector<double> probabilities;
  bool rejected = false;
  /** In the frame of the cloud given to run(). Meaningless if has_grasp is false. */
  Grasp grasp;
  /** False if every grasp strategy failed (warnings say why); the classification still holds. */
  bool has_grasp = false;
  /** Milliseconds per stage in run order: each filter by its name, then "alignment",
   * "signature", "classifier", "grasp" and "total". */
  std::vector<std::pair<std::string, double>> timings_ms;
  /** Grasp fallbacks and other problems that did not stop the run, one sentence each. */
  std::vector<std::string> warnings;
  /** The camera position the grasp strategies were given, in the frame of the cloud given to
   * run(); nullopt when it was not known or not used (warnings then say why). */
  std::optional<Eigen::Vector3f> sensor_origin;
  /** The up direction the alignment stood the object on, in the frame of the cloud given to run()
   * (unit length). */
  Eigen::Vector3f up = Eigen::Vector3f::UnitZ();
  std::size_t input_points = 0;
  /** Finite points after the filters: what the signature and grasp saw (aligned_cloud's size). */
  std::size_t filtered_points = 0;
  /** Maps the frame of the cloud given to run() to the aligned frame the signature and the grasp
   * estimators work in (+Z up, base on z = 0; see UprightAlignment). */
  Eigen::Affine3f input_to_aligned = Eigen::Affine3f::Identity();
  /** The filtered cloud in the aligned frame: what the signature and the grasp estimators saw
   * (for drawing and debugging; shared, not copied). */
  pcl::PointCloud<pcl::PointXYZ>::ConstPtr aligned_cloud;

  /** The time of a stage, or a negative value if there is none of that name. */
  double
  timing(const std::string& stage) const
  {
    for (const auto& entry : timings_ms)
      if (entry.first == stage)
        return entry.second;
    return -1.0;
  }
};

}  // namespace pcl_grasp
