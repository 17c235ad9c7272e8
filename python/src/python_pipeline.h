#pragma once

#include "python_result.h"
#include "python_scene_result.h"

#include <pcl_grasp/grasping/gripper_model.h>
#include <pcl_grasp/pipeline/pipeline.h>
#include <pcl_grasp/pipeline/pipeline_config.h>
#include <pcl_grasp/pipeline/scene_pipeline.h>

#include <pybind11/pybind11.h>

#include <memory>
#include <mutex>
#include <optional>
#include <shared_mutex>
#include <string>
#include <vector>

namespace pcl_grasp_python
{
/** pcl_grasp.Pipeline: a Pipeline<pcl::PointXYZ> from a configuration file, run on numpy arrays.
 *
 * classify() converts the array into a cloud (the one copy: the pipeline needs PCL's 16-byte
 * points) and runs the pipeline with the GIL released, so that threads with a Pipeline each run
 * in parallel. The C++ Pipeline is for one thread at a time; a mutex makes a second thread that
 * calls the same Pipeline wait instead of racing with the first. The input cloud is kept for the
 * next call (unless the pipeline still holds it) so that a stream of arrays refills the same
 * memory, as the pipeline does with its stages' clouds.
 *
 * Building a Pipeline loads its model bundle with libsvm, which switches the whole process's
 * locale and back (setlocale is not thread-safe: two loads at once corrupt the heap, and a run
 * formatting a message meanwhile reads a locale being freed). So construction, without the GIL,
 * holds constructionMutex() exclusively and classify holds it shared: runs go on in parallel,
 * a construction waits for them and they for it. */
class PythonPipeline
{
public:
  /** config: a pipeline.yaml (default: defaultConfigPath()); model: a bundle folder replacing the
   * configuration's; gripper: replaces the configuration's. FileNotFound for a path that does not
   * exist; ConfigError, ModelError, ParameterError as the library throws them. */
  PythonPipeline(const std::optional<std::string>& config, const std::optional<std::string>& model,
                 const std::optional<pcl_grasp::GripperModel>& gripper);

  /** points: see viewPoints; sensor_origin: None or three numbers; up: None (the
   * configuration's), an axis name or three numbers. GIL held on entry and exit. */
  PythonResult
  classify(const pybind11::object& points, const pybind11::object& sensor_origin,
           const pybind11::object& up);

  /** A file as pcl_grasp_classify takes it (classifyFile): loaded with units and mesh_points, up
   * given to the alignment (so the grasp is in the file's frame), the camera from the file's
   * VIEWPOINT unless sensor_origin (file frame and units) is given or ignore_file_sensor_origin.
   * FileNotFound for a path that does not exist. GIL held on entry and exit. */
  PythonResult
  classifyFile(const std::string& path, double scale_to_m, std::size_t mesh_points,
               const pybind11::object& up, const pybind11::object& sensor_origin,
               bool ignore_file_sensor_origin);

  /** A whole frame through a ScenePipeline<pcl::PointXYZ> of the configuration (its scene:
   * section), built at the first call: points (H, W, 3) organized or (N, 3), see viewFrame; every
   * point kept, so that the objects' indices are the array's; sensor_origin and
   * sensor_orientation: the camera's pose in the points' frame (None: the origin and identity, a
   * camera frame; see optionalOrientation); up: None (the configuration's scene.table.up) or
   * the table's expected up. GIL held on entry and exit. */
  PythonSceneResult
  classifyScene(const pybind11::object& points, const pybind11::object& sensor_origin,
                const pybind11::object& sensor_orientation, const pybind11::object& up);

  const std::string&
  configPath() const
  {
    return config_path_;
  }
  const pcl_grasp::PipelineConfig&
  config() const
  {
    return config_;
  }
  std::vector<std::string>
  classes() const;
  std::string
  signatureName() const;
  pcl_grasp::GripperModel
  gripper() const;

  /** See the class comment. */
  static std::shared_mutex&
  constructionMutex();

private:
  /** scene_, built if it is not yet. GIL released. */
  pcl_grasp::ScenePipeline<pcl::PointXYZ>&
  scenePipeline();

  /** The alignment with up (None: the configuration's). GIL held. */
  pcl_grasp::UprightAlignmentParameters
  alignmentWith(const pybind11::object& up) const;

  std::string config_path_;
  pcl_grasp::PipelineConfig config_;
  pcl_grasp::Pipeline<pcl::PointXYZ> pipeline_;
  std::mutex run_mutex_;  ///< held (without the GIL) while pipeline_ and input_ are in use
  pcl::PointCloud<pcl::PointXYZ>::Ptr input_;
  /** Built by the first classifyScene (constructionMutex held), then used under run_mutex_. */
  std::unique_ptr<pcl_grasp::ScenePipeline<pcl::PointXYZ>> scene_;
  pcl::PointCloud<pcl::PointXYZ>::Ptr frame_;
};

}  // namespace pcl_grasp_python
