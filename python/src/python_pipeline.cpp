#include "python_pipeline.h"

#include "bindings.h"
#include "points_view.h"
#include "python_errors.h"
#include "python_values.h"

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/pipeline/file_classification.h>
#include <pcl_grasp/pipeline/scene_config.h>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <memory>
#include <string>
#include <variant>

namespace py = pybind11;

namespace pcl_grasp_python
{
namespace
{
namespace fs = std::filesystem;

std::size_t
meshPoints(long long points)
{
  if (points < 1 || points > kMaxMeshPoints)
    throw pcl_grasp::ParameterError("points must be in [1, " + std::to_string(kMaxMeshPoints) +
                                    "], got " + std::to_string(points));
  return static_cast<std::size_t>(points);
}

std::string
chosenConfigPath(const std::optional<std::string>& config)
{
  const std::string path = config ? *config : pcl_grasp::defaultConfigPath();
  requireExists(path);
  return path;
}

pcl_grasp::PipelineConfig
loadConfig(const std::string& path, const std::optional<std::string>& model,
           const std::optional<pcl_grasp::GripperModel>& gripper)
{
  pcl_grasp::PipelineConfig config = pcl_grasp::loadPipelineConfig(path);
  if (model) {
    requireExists(*model);
    pcl_grasp::setModelFolder(config, *model);
  }
  if (gripper) {
    gripper->validate();
    config.grasp_plan.gripper = *gripper;
  }
  // The objects of a frame go through the scene section's own pipeline: the same gripper there.
  if (gripper && config.scene && config.scene->object_pipeline) {
    auto scene = std::make_shared<pcl_grasp::SceneConfig>(*config.scene);
    auto objects = std::make_shared<pcl_grasp::PipelineConfig>(*scene->object_pipeline);
    objects->grasp_plan.gripper = *gripper;
    scene->object_pipeline = objects;
    config.scene = scene;
  }
  return config;
}

/** What the app adds when its loader drops a file's non-finite points (same words). */
std::string
droppedWarning(std::size_t dropped)
{
  return std::to_string(dropped) + " points with a NaN or infinite coordinate were dropped";
}
}  // namespace

PythonPipeline::PythonPipeline(const std::optional<std::string>& config,
                               const std::optional<std::string>& model,
                               const std::optional<pcl_grasp::GripperModel>& gripper)
  : config_path_(chosenConfigPath(config)), config_(loadConfig(config_path_, model, gripper)),
    pipeline_(config_)
{}

PythonResult
PythonPipeline::classify(const py::object& points, const py::object& sensor_origin,
                         const py::object& up)
{
  const PointsView view = viewPoints(points, "points");
  const std::optional<Eigen::Vector3f> origin = optionalVector3(sensor_origin, "sensor_origin");
  const pcl_grasp::UprightAlignmentParameters alignment = alignmentWith(up);

  PythonResult out;
  out.sensor_origin_source =
      origin ? pcl_grasp::SensorOriginSource::option : pcl_grasp::SensorOriginSource::none;
  {
    const py::gil_scoped_release release;
    const std::shared_lock<std::shared_mutex> no_construction(constructionMutex());
    const std::lock_guard<std::mutex> lock(run_mutex_);
    if (!input_ || input_.use_count() > 1)
      input_ = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    const std::size_t dropped = copyFinitePoints(view, *input_, "points");
    pipeline_.setAlignment(alignment);
    out.result = pipeline_.run(input_, origin);
    if (dropped > 0)
      out.result.warnings.insert(out.result.warnings.begin(), droppedWarning(dropped));
  }
  return out;
}

PythonResult
PythonPipeline::classifyFile(const std::string& path, double scale_to_m, std::size_t mesh_points,
                             const py::object& up, const py::object& sensor_origin,
                             bool ignore_file_sensor_origin)
{
  requireExists(path);
  pcl_grasp::SensorOriginPolicy policy;
  policy.given = optionalVector3(sensor_origin, "sensor_origin");
  policy.ignore_file = ignore_file_sensor_origin;
  if (policy.given && ignore_file_sensor_origin)
    throw pcl_grasp::ParameterError(
        "sensor_origin and ignore_file_sensor_origin=True exclude each other");
  pcl_grasp::io::LoadOptions options;
  options.mesh_points = mesh_points;
  options.scale_to_m = scale_to_m;
  pcl_grasp::io::validateLoadOptions(options);
  const pcl_grasp::UprightAlignmentParameters alignment = alignmentWith(up);

  PythonResult out;
  {
    const py::gil_scoped_release release;
    const std::shared_lock<std::shared_mutex> no_construction(constructionMutex());
    const std::lock_guard<std::mutex> lock(run_mutex_);
    pipeline_.setAlignment(alignment);
    pcl_grasp::FileClassification classified =
        pcl_grasp::classifyFile(pipeline_, path, options, policy);
    out.result = std::move(classified.result);
    out.sensor_origin_source = classified.sensor_origin_source;
  }
  return out;
}

PythonSceneResult
PythonPipeline::classifyScene(const py::object& points, const py::object& sensor_origin,
                              const py::object& sensor_orientation, const py::object& up)
{
  const FrameView view = viewFrame(points, "points");
  const std::optional<Eigen::Vector3f> origin = optionalVector3(sensor_origin, "sensor_origin");
  const std::optional<Eigen::Quaternionf> orientation =
      optionalOrientation(sensor_orientation, "sensor_orientation");
  std::optional<Eigen::Vector3f> table_up =
      config_.scene ? config_.scene->table.expected_up : pcl_grasp::SceneConfig{}.table.expected_up;
  if (!up.is_none())
    table_up = upDirection(up, "up");

  PythonSceneResult out;
  {
    const py::gil_scoped_release release;
    pcl_grasp::ScenePipeline<pcl::PointXYZ>& scene = scenePipeline();
    const std::shared_lock<std::shared_mutex> no_construction(constructionMutex());
    const std::lock_guard<std::mutex> lock(run_mutex_);
    if (scene.getSceneConfig().table.expected_up != table_up) {
      pcl_grasp::SceneConfig changed = scene.getSceneConfig();
      changed.table.expected_up = table_up;
      scene.setSceneConfig(changed);
    }
    if (!frame_ || frame_.use_count() > 1)
      frame_ = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    copyFrame(view, *frame_);
    if (origin)
      frame_->sensor_origin_.head<3>() = *origin;
    if (orientation)
      frame_->sensor_orientation_ = *orientation;
    out.result = scene.run(frame_);
  }
  return out;
}

pcl_grasp::ScenePipeline<pcl::PointXYZ>&
PythonPipeline::scenePipeline()
{
  {
    const std::lock_guard<std::mutex> lock(run_mutex_);
    if (scene_)
      return *scene_;
  }
  // Loads a bundle: alone, as a construction (the class comment says why); the run mutex after
  // it, in the order classify takes them.
  const std::unique_lock<std::shared_mutex> alone(constructionMutex());
  const std::lock_guard<std::mutex> lock(run_mutex_);
  if (!scene_)
    scene_ = std::make_unique<pcl_grasp::ScenePipeline<pcl::PointXYZ>>(config_);
  return *scene_;
}

pcl_grasp::UprightAlignmentParameters
PythonPipeline::alignmentWith(const py::object& up) const
{
  pcl_grasp::UprightAlignmentParameters alignment = config_.alignment;
  if (!up.is_none())
    alignment.up = upDirection(up, "up");
  return alignment;
}

std::shared_mutex&
PythonPipeline::constructionMutex()
{
  static std::shared_mutex mutex;
  return mutex;
}

std::vector<std::string>
PythonPipeline::classes() const
{
  const auto& svm = pipeline_.getClassifier();
  return svm ? svm->classes() : std::vector<std::string>{};
}

std::string
PythonPipeline::signatureName() const
{
  const auto& signature = pipeline_.getSignature();
  return signature ? signature->name() : std::string();
}

pcl_grasp::GripperModel
PythonPipeline::gripper() const
{
  return pipeline_.getGraspPlanner()->getPlan().gripper;
}

void
bindPipeline(py::module_& m)
{
  py::class_<PythonPipeline>(
      m, "Pipeline",
      "The whole chain for one segmented object: the configuration's filter stages, upright "
      "alignment, shape signature, one-vs-rest classifier and grasp planner "
      "(docs/pipeline.md).\n\n"
      "config: a pipeline.yaml (str or path-like; default: the shipped "
      "models/default/pipeline.yaml, see default_config_path()); model: a model bundle folder "
      "that replaces the configuration's model; gripper: a GripperModel that replaces the "
      "configuration's.\n\n"
      "Raises FileNotFoundError for a config or model path that does not exist, ConfigError, "
      "ModelError or ParameterError for one that cannot be used.\n\n"
      "One Pipeline runs one classification at a time (a second thread calling the same one "
      "waits); use one Pipeline per thread to run in parallel.")
      .def(py::init([](const std::optional<fs::path>& config, const std::optional<fs::path>& model,
                       const std::optional<pcl_grasp::GripperModel>& gripper) {
             std::optional<std::string> config_path, model_path;
             if (config)
               config_path = config->string();
             if (model)
               model_path = model->string();
             const py::gil_scoped_release release;
             const std::unique_lock<std::shared_mutex> alone(PythonPipeline::constructionMutex());
             return std::make_unique<PythonPipeline>(config_path, model_path, gripper);
           }),
           py::arg("config") = py::none(), py::arg("model") = py::none(), py::kw_only(),
           py::arg("gripper") = py::none())
      .def("classify", &PythonPipeline::classify, py::arg("points"), py::kw_only(),
           py::arg("sensor_origin") = py::none(), py::arg("up") = py::none(),
           "Classifies one object and plans its grasp; returns a Result.\n\n"
           "points: (N, 3) x, y, z in metres, float32 or float64, C or Fortran order or any "
           "strides (or anything numpy.asarray makes one of, e.g. Open3D's pcd.points). Rows "
           "with a NaN or infinite coordinate are dropped (Result.warnings says how many), as "
           "pcl_grasp_classify drops them from a file. The values are copied once into the "
           "pipeline's cloud.\n"
           "sensor_origin: the camera position (x, y, z) in the points' frame, metres, or None "
           "if not known; the grasp is then approached from the camera's side.\n"
           "up: the object's up direction in the points' frame: three numbers or an axis name "
           "('+Z', '-Y', ...); None: the configuration's alignment.up ((0, 0, 1) in the shipped "
           "one).\n\n"
           "The GIL is released while the pipeline runs.\n\n"
           "Raises InputError (a ValueError) for an array of the wrong shape or dtype, an empty "
           "or all-NaN one, coordinates beyond 1e5 m, or an object the pipeline cannot use; "
           "ParameterError (a ValueError) for a bad sensor_origin or up.")
      .def(
          "classify_file",
          [](PythonPipeline& p, const fs::path& path, const std::variant<std::string, double>& units,
             const py::object& up, long long points, const py::object& sensor_origin,
             bool ignore_file_sensor_origin) {
            return p.classifyFile(path.string(), unitScale(units), meshPoints(points), up,
                                  sensor_origin, ignore_file_sensor_origin);
          },
          py::arg("path"), py::kw_only(), py::arg("units") = "m", py::arg("up") = py::none(),
          py::arg("points") = 5000, py::arg("sensor_origin") = py::none(),
          py::arg("ignore_file_sensor_origin") = false,
          "Classifies an object file (PCD, PLY, OBJ, STL, OFF) exactly as pcl_grasp_classify "
          "does: Result.to_dict() is the app's JSON line for the file (without \"file\"), "
          "sensor_origin_source included.\n\n"
          "units: 'm', 'mm', 'cm' or a factor to metres; points: points sampled from a mesh; "
          "up: the file's up direction, given to the alignment as the app's --up (so the grasp "
          "is in the file's own frame; None: the configuration's); the camera position is the "
          "PCD's VIEWPOINT (sensor_origin_source 'file') unless sensor_origin gives one in the "
          "file's frame and units ('option', the app's --sensor-origin) or "
          "ignore_file_sensor_origin=True ('none', --no-sensor-origin). Rows with a NaN are "
          "dropped, and counted in the first warning. The GIL is released while it runs.\n\n"
          "Raises FileNotFoundError for a path that does not exist, InputError (a ValueError) "
          "for a file that cannot be read or used, ParameterError for bad options.")
      .def("classify_scene", &PythonPipeline::classifyScene, py::arg("points"), py::kw_only(),
           py::arg("sensor_origin") = py::none(), py::arg("sensor_orientation") = py::none(),
           py::arg("up") = py::none(),
           "Finds the table and the objects on it in a whole depth-camera frame, classifies each "
           "and plans its grasp, checked against the table and the other objects "
           "(ScenePipeline, the configuration's scene: section; docs/scenes.md); returns a "
           "SceneResult. SceneResult.to_dict(indices=True) is pcl_grasp_classify --scene "
           "--indices's JSON line for the same frame (without \"file\").\n\n"
           "points: an (H, W, 3) organized frame (a depth image's points, NaN where the camera "
           "saw nothing: the fast path) or an (N, 3) array, metres, float32 or float64, any "
           "order. Every point is kept, NaN ones too, so that each SceneObject.indices index the "
           "array (row-major: numpy.unravel_index(indices, (H, W))).\n"
           "sensor_origin, sensor_orientation: the camera's pose in the points' frame, as a PCD's "
           "VIEWPOINT gives it to the app: its position (three numbers) and its orientation, a "
           "quaternion (w, x, y, z) or a 3x3 rotation matrix (camera to points' frame); None: "
           "(0, 0, 0) and the identity, the frame is the camera's own. An organized frame's "
           "normals are estimated in the camera's frame, so a frame in another needs both.\n"
           "up: the table's expected up in the points' frame (three numbers or an axis name); "
           "None: the configuration's scene.table.up ((0, -1, 0) in the shipped one: a Kinect "
           "or RealSense driver's camera frame has +Y down).\n\n"
           "The grasps, centroids and table are in the points' frame. A frame without a table or "
           "without objects is not an error: SceneResult.warnings says so. The GIL is released "
           "while it runs.\n\n"
           "Raises InputError (a ValueError) for an array of the wrong shape or dtype, an empty "
           "one, a point beyond 1e5 m or a non-finite sensor_origin; ParameterError for a bad "
           "sensor_origin, sensor_orientation or up. (A scene: section that cannot be used is "
           "the constructor's ConfigError.)")
      .def_property_readonly("config_path", &PythonPipeline::configPath,
                             "The configuration file it was built from.")
      .def_property_readonly("classes", &PythonPipeline::classes,
                             "The classifier's classes, in its order.")
      .def_property_readonly("signature", &PythonPipeline::signatureName,
                             "The signature's name, e.g. 'ours'.")
      .def_property_readonly("gripper", &PythonPipeline::gripper,
                             "The GripperModel the grasps are planned for (a copy).")
      .def_property_readonly(
          "up", [](const PythonPipeline& p) { return toArray(p.config().alignment.up); },
          "The configuration's up direction: what classify uses when up is None.")
      .def_property_readonly(
          "model_folder", [](const PythonPipeline& p) { return p.config().model_folder; },
          "The model bundle folder in use.")
      .def("__repr__", [](const PythonPipeline& p) {
        return "Pipeline(config='" + p.configPath() + "', model='" + p.config().model_folder +
               "', signature='" + p.signatureName() + "')";
      });
}

}  // namespace pcl_grasp_python
