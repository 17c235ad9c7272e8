#pragma once

#include <pcl_grasp/io/load_options.h>
#include <pcl_grasp/pipeline/pipeline.h>
#include <pcl_grasp/pipeline/pipeline_config.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <string>

namespace pcl_grasp
{
/** The paper's API for a controller that wants just the class and where to grip: a
 * Pipeline<pcl::PointXYZ> behind four calls. The work is done on the first get after a set.
 *
 * \code
 * pcl_grasp::Classify classify;  // models/default/pipeline.yaml
 * classify.setPointCloud("mug.pcd");
 * const std::string label = classify.getObjectClass();
 * const Eigen::Vector3f point = classify.getGrippingPoint();
 * const Eigen::Vector3f approach = classify.getGrippingVector();
 * \endcode
 *
 * Positions are in the frame (and units, metres for files) of the cloud given. */
class Classify
{
public:
  /** Loads the configuration and its bundle. Throws ConfigError / ModelError (see Pipeline). */
  explicit Classify(const std::string& config_path = defaultConfigPath());
  explicit Classify(const PipelineConfig& config);
  /** Uses a pipeline built in code; throws ParameterError for a null one. */
  explicit Classify(const std::shared_ptr<Pipeline<pcl::PointXYZ>>& pipeline);

  /** The object to classify, +Z up (or the configuration's alignment.up). Throws InputError for
   * a null cloud. */
  void
  setPointCloud(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud);
  /** Loads a file (io::loadObject: PCD, PLY, OBJ, STL, OFF; meshes sampled); options carry the
   * units and the file's up axis. Throws InputError naming the file. */
  void
  setPointCloud(const std::string& file, const io::LoadOptions& options = {});

  /** The camera position in the frame of the cloud set, metres, for every later result: it
   * overrides the cloud's sensor_origin_ (which loading a PCD fills from its VIEWPOINT). nullopt:
   * the camera position is not known. Throws ParameterError for a non-finite one. */
  void
  setSensorOrigin(const std::optional<Eigen::Vector3f>& sensor_origin);
  /** Back to the default: the cloud's own sensor_origin_, unless it is (0, 0, 0). */
  void
  useCloudSensorOrigin();

  /** "bottle", "plate", "mug" (the bundle's classes) or "unknown". Throws InputError before any
   * setPointCloud; whatever Pipeline::run throws. */
  std::string
  getObjectClass();
  /** Grasp::position. Throws as getObjectClass, and InputError if no grasp could be planned. */
  Eigen::Vector3f
  getGrippingPoint();
  /** Grasp::approach(): the unit direction the gripper moves in towards the gripping point. */
  Eigen::Vector3f
  getGrippingVector();
  /** Everything the pipeline found (margins, timings, warnings). */
  const PipelineResult&
  getResult();

  const std::shared_ptr<Pipeline<pcl::PointXYZ>>&
  getPipeline() const
  {
    return pipeline_;
  }

  static const char*
  getClassName()
  {
    return "Classify";
  }

private:
  const PipelineResult&
  compute();
  const Grasp&
  grasp();

  std::shared_ptr<Pipeline<pcl::PointXYZ>> pipeline_;
  pcl::PointCloud<pcl::PointXYZ>::ConstPtr cloud_;
  /** Set by setSensorOrigin: sensor_origin_ replaces the cloud's. */
  bool sensor_origin_given_ = false;
  std::optional<Eigen::Vector3f> sensor_origin_;
  std::optional<PipelineResult> result_;
};

}  // namespace pcl_grasp
