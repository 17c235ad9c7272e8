#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/core/named_registry.h>
#include <pcl_grasp/features/signature_estimator.h>
#include <pcl_grasp/pipeline/filter_stage_registry.h>
#include <pcl_grasp/pipeline/pipeline_config.h>
#include <pcl_grasp/pipeline/scene_config.h>
#include <pcl_grasp/segmentation/table_plane_segmentation.h>
#include <pcl_grasp/segmentation/tabletop_object_extraction.h>

#include <pcl/point_types.h>

#include <yaml-cpp/depthguard.h>

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace pcl_grasp
{
namespace pipeline_detail
{
std::string
configMessage(const std::string& source, const std::string& key, const std::string& message)
{
  std::string text = message;
  const std::string prefix = source + ": ";
  if (text.rfind(prefix, 0) == 0)
    text = text.substr(prefix.size());
  return source + ": " + key + ": " + text;
}
}  // namespace pipeline_detail

namespace
{
namespace fs = std::filesystem;
using pipeline_detail::configMessage;

/** Runs read(parameters) over the map at key, turning its errors into "<source>: <key>.<...>". */
template <typename Read>
void
readSection(const YAML::Node& node, const std::string& source, const std::string& key, Read read)
{
  try {
    StageParameters parameters(node);
    read(parameters);
    parameters.finish();
  }
  catch (const ConfigError& e) {
    throw ConfigError(configMessage(source, key, e.what()));
  }
}

std::vector<std::string>
stringList(const YAML::Node& node, const std::string& key)
{
  std::vector<std::string> values;
  if (node.IsScalar()) {
    values.push_back(node.Scalar());
    return values;
  }
  if (!node.IsSequence())
    throw ConfigError(key + ": expected a list of names");
  for (std::size_t i = 0; i < node.size(); ++i) {
    if (!node[i].IsScalar())
      throw ConfigError(key + "[" + std::to_string(i) + "]: expected a name");
    values.push_back(node[i].Scalar());
  }
  return values;
}

bool
filterTypeKnown(const std::string& type, std::vector<std::string>& known)
{
  std::set<std::string> names;
  for (const auto& n : filterStageNames<pcl::PointXYZ>())
    names.insert(n);
  for (const auto& n : filterStageNames<pcl::PointXYZRGB>())
    names.insert(n);
  for (const auto& n : filterStageNames<pcl::PointNormal>())
    names.insert(n);
  known.assign(names.begin(), names.end());
  return names.count(type) > 0;
}

/** Builds the stage once for a point type that has it: bad parameters fail at parse time. */
void
checkFilterStage(const FilterStageConfig& entry)
{
  const auto has = [&](const std::vector<std::string>& names) {
    return std::find(names.begin(), names.end(), entry.type) != names.end();
  };
  if (has(filterStageNames<pcl::PointXYZ>()))
    makeFilterStage<pcl::PointXYZ>(entry.type, entry.name, entry.parameters);
  else if (has(filterStageNames<pcl::PointXYZRGB>()))
    makeFilterStage<pcl::PointXYZRGB>(entry.type, entry.name, entry.parameters);
  else
    makeFilterStage<pcl::PointNormal>(entry.type, entry.name, entry.parameters);
}

std::vector<FilterStageConfig>
readFilters(const YAML::Node& node, const std::string& source)
{
  std::vector<FilterStageConfig> filters;
  if (node.IsNull())
    return filters;
  if (!node.IsSequence())
    throw ConfigError(source + ": filters: expected a list of stages (- type: ...)");
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string key = "filters[" + std::to_string(i) + "]";
    const YAML::Node item = node[i];
    if (!item.IsMap())
      throw ConfigError(source + ": " + key + ": expected a map with a 'type'");
    FilterStageConfig entry;
    entry.parameters = YAML::Node(YAML::NodeType::Map);
    for (const auto& field : item) {
      const std::string name = field.first.Scalar();
      if (name == "type" || name == "name") {
        if (!field.second.IsScalar() || field.second.Scalar().empty())
          throw ConfigError(source + ": " + key + "." + name + ": expected a non-empty name");
        (name == "type" ? entry.type : entry.name) = field.second.Scalar();
      }
      else if (name == "params" || name == "parameters") {
        if (!field.second.IsMap())
          throw ConfigError(source + ": " + key + "." + name + ": expected a map");
        for (const auto& parameter : field.second)
          entry.parameters[parameter.first.Scalar()] = parameter.second;
      }
      else
        entry.parameters[name] = field.second;
    }
    if (entry.type.empty())
      throw ConfigError(source + ": " + key + ": missing 'type'");
    if (entry.name.empty())
      entry.name = entry.type;
    std::vector<std::string> known;
    if (!filterTypeKnown(entry.type, known))
      throw ConfigError(source + ": " + key + ".type: unknown filter stage '" + entry.type +
                        "' (registered: " + joinNames(known) + ")");
    const std::string described = key + " (" + entry.name + ")";
    try {
      checkFilterStage(entry);
    }
    catch (const ConfigError& e) {
      throw ConfigError(configMessage(source, described, e.what()));
    }
    catch (const ParameterError& e) {
      throw ConfigError(configMessage(source, described, e.what()));
    }
    filters.push_back(entry);
  }
  return filters;
}

UprightAlignmentParameters
readAlignment(const YAML::Node& node, const std::string& source)
{
  UprightAlignmentParameters alignment = PipelineConfig::defaultAlignment();
  readSection(node, source, "alignment", [&](StageParameters& p) {
    alignment.up = p.get("up", alignment.up);
    alignment.normalize_yaw = p.get("normalize_yaw", alignment.normalize_yaw);
    const std::string centre = p.get("centre", "bounding_box");
    if (centre == "bounding_box")
      alignment.centre = UprightAlignmentParameters::Centre::bounding_box;
    else if (centre == "centroid")
      alignment.centre = UprightAlignmentParameters::Centre::centroid;
    else
      throw ConfigError("centre: expected bounding_box or centroid, got '" + centre + "'");
  });
  if (!alignment.up.allFinite() || alignment.up.isZero(0.f))
    throw ConfigError(source + ": alignment.up: must be a finite, non-zero vector");
  return alignment;
}

GraspPlan
readGraspPlan(const YAML::Node& node, const std::string& source)
{
  GraspPlan plan = GraspPlan::defaults();
  const auto known = graspEstimatorNames();
  readSection(node, source, "grasp", [&](StageParameters& p) {
    const YAML::Node strategies = p.node("strategies");
    if (strategies) {
      if (!strategies.IsMap())
        throw ConfigError("strategies: expected a map of class: [strategy, ...]");
      for (const auto& entry : strategies) {
        const std::string object_class = entry.first.Scalar();
        const std::string key = "strategies." + object_class;
        auto names = stringList(entry.second, key);
        if (names.empty())
          throw ConfigError(key + ": expected at least one strategy");
        for (const auto& name : names)
          if (std::find(known.begin(), known.end(), name) == known.end())
            throw ConfigError(key + ": unknown grasp estimator '" + name + "' (registered: " +
                              joinNames(known) + ")");
        plan.strategies[object_class] = names;
      }
    }
    const YAML::Node gripper = p.node("gripper");
    if (gripper) {
      try {
        StageParameters g(gripper);
        GripperModel& model = plan.gripper;
        model.max_opening = g.get("max_opening", model.max_opening);
        model.finger_depth = g.get("finger_depth", model.finger_depth);
        model.finger_width = g.get("finger_width", model.finger_width);
        model.palm_width = g.get("palm_width", model.palm_width);
        model.palm_depth = g.get("palm_depth", model.palm_depth);
        g.finish();
        model.validate();
      }
      catch (const ConfigError& e) {
        throw ConfigError(std::string("gripper.") + e.what());
      }
      catch (const ParameterError& e) {
        throw ConfigError(std::string("gripper: ") + e.what());
      }
    }
  });
  return plan;
}

void
checkSignatureName(const std::string& name, const std::string& source)
{
  const auto known = signatureEstimatorNames();
  std::stringstream parts(name);
  std::string part;
  bool any = false;
  while (std::getline(parts, part, '+')) {
    any = true;
    if (std::find(known.begin(), known.end(), part) == known.end())
      throw ConfigError(source + ": signature: unknown signature '" + part + "' (registered: " +
                        joinNames(known) + ")");
  }
  if (!any)
    throw ConfigError(source + ": signature: empty name");
}

std::string
sourceTreeConfigPath()
{
  // Set by CMake: __FILE__ is not reliable, ccache's base_dir makes it relative to the build dir.
  return (fs::path(PCL_GRASP_SOURCE_MODELS_DIR) / "default" / "pipeline.yaml")
      .lexically_normal()
      .string();
}

std::string
installedConfigPath()
{
  Dl_info info;
  if (dladdr(reinterpret_cast<void*>(&sourceTreeConfigPath), &info) == 0 || !info.dli_fname)
    return {};
  std::error_code error;
  const fs::path library = fs::canonical(info.dli_fname, error);
  if (error)
    return {};
  // <prefix>/lib/libpcl_grasp_pipeline.so, or <prefix>/lib/<multiarch>/... on Debian.
  const fs::path relative =
      fs::path("share") / "pcl_grasp" / "models" / "default" / "pipeline.yaml";
  fs::path prefix = library.parent_path().parent_path();
  for (int level = 0; level < 2 && !prefix.empty(); ++level, prefix = prefix.parent_path())
    if (fs::is_regular_file(prefix / relative, error))
      return (prefix / relative).string();
  return (library.parent_path().parent_path() / relative).string();
}
PipelineConfig
parseRoot(const YAML::Node& root, const std::string& base_dir, const std::string& source,
          bool allow_scene);

/** Reads a sub-map of the scene section with its own key prefix in messages ("table.", ...). */
template <typename Read>
void
readSceneSection(const YAML::Node& node, const std::string& key, Read read)
{
  if (!node)
    return;
  try {
    StageParameters parameters(node);
    read(parameters);
    parameters.finish();
  }
  catch (const ConfigError& e) {
    throw ConfigError(key + "." + e.what());
  }
}

std::size_t
countValue(StageParameters& p, const std::string& key, std::size_t fallback)
{
  const unsigned int value =
      p.get(key, static_cast<unsigned int>(std::min<std::size_t>(fallback, 0xffffffffu)));
  return static_cast<std::size_t>(value);
}

std::shared_ptr<const SceneConfig>
readScene(const YAML::Node& node, const YAML::Node& root, const std::string& base_dir,
          const std::string& source)
{
  auto scene = std::make_shared<SceneConfig>();
  YAML::Node pipeline;
  readSection(node, source, "scene", [&](StageParameters& p) {
    readSceneSection(p.node("table"), "table", [&](StageParameters& t) {
      TablePlaneSegmentationParameters& table = scene->table;
      // up: ~ (or no up) leaves it unknown.
      if (t.node("up"))
        table.expected_up = t.get("up", Eigen::Vector3f(Eigen::Vector3f::UnitZ()));
      table.max_tilt_deg = t.get("max_tilt_deg", table.max_tilt_deg);
      table.distance_threshold_m = t.get("distance_threshold_m", table.distance_threshold_m);
      table.min_inliers = countValue(t, "min_inliers", table.min_inliers);
      table.pixel_step = t.get("pixel_step", table.pixel_step);
      table.angular_threshold_deg = t.get("angular_threshold_deg", table.angular_threshold_deg);
      table.max_depth_change_factor =
          t.get("max_depth_change_factor", table.max_depth_change_factor);
      table.normal_smoothing_size = t.get("normal_smoothing_size", table.normal_smoothing_size);
      table.connection_distance_m = t.get("connection_distance_m", table.connection_distance_m);
      table.normal_tolerance_deg = t.get("normal_tolerance_deg", table.normal_tolerance_deg);
      table.max_iterations = t.get("max_iterations", table.max_iterations);
      table.max_ransac_points = countValue(t, "max_ransac_points", table.max_ransac_points);
      table.max_planes = t.get("max_planes", table.max_planes);
    });
    readSceneSection(p.node("objects"), "objects", [&](StageParameters& o) {
      TabletopObjectExtractionParameters& objects = scene->objects;
      objects.min_height_m = o.get("min_height_m", objects.min_height_m);
      objects.max_height_m = o.get("max_height_m", objects.max_height_m);
      objects.cluster_tolerance_m = o.get("cluster_tolerance_m", objects.cluster_tolerance_m);
      objects.surface_tolerance_m = o.get("surface_tolerance_m", objects.surface_tolerance_m);
      objects.measure_along_table = o.get("measure_along_table", objects.measure_along_table);
      objects.min_surface_points = countValue(o, "min_surface_points", objects.min_surface_points);
      objects.min_cluster_points = countValue(o, "min_cluster_points", objects.min_cluster_points);
      objects.max_cluster_points = countValue(o, "max_cluster_points", objects.max_cluster_points);
      scene->max_objects = countValue(o, "max_objects", scene->max_objects);
    });
    readSceneSection(p.node("collision"), "collision", [&](StageParameters& c) {
      SceneCollisionCheck::Parameters& collision = scene->collision;
      scene->check_collisions = c.get("enabled", scene->check_collisions);
      collision.tolerance = c.get("tolerance_m", collision.tolerance);
      collision.min_points = countValue(c, "min_points", collision.min_points);
      collision.shape.approach_margin = c.get("approach_margin_m", collision.shape.approach_margin);
      collision.shape.opening_clearance =
          c.get("opening_clearance_m", collision.shape.opening_clearance);
      collision.shape.fingertip_reach = c.get("fingertip_reach_m", collision.shape.fingertip_reach);
      collision.shape.finger_thickness =
          c.get("finger_thickness_m", collision.shape.finger_thickness);
      collision.shape.palm_thickness = c.get("palm_thickness_m", collision.shape.palm_thickness);
      scene->obstacle_headroom_m = c.get("headroom_m", scene->obstacle_headroom_m);
    });
    scene->max_unorganized_points =
        countValue(p, "max_unorganized_points", scene->max_unorganized_points);
    pipeline = p.node("pipeline");
    if (pipeline && !pipeline.IsMap())
      throw ConfigError("pipeline: expected a map of top-level keys (filters, grasp, ...)");
  });
  // Values out of range, named as the stages name them.
  try {
    TablePlaneSegmentation<pcl::PointXYZ>().setParameters(scene->table);
    TabletopObjectExtraction<pcl::PointXYZ>().setParameters(scene->objects);
    SceneCollisionCheck{scene->collision};
    validateSceneConfig(*scene);
  }
  catch (const ParameterError& e) {
    throw ConfigError(configMessage(source, "scene", e.what()));
  }
  if (pipeline) {
    // The file's own keys, those of scene.pipeline replacing them.
    YAML::Node merged = YAML::Clone(root);
    merged.remove("scene");
    for (const auto& entry : pipeline)
      merged[entry.first.Scalar()] = YAML::Clone(entry.second);
    scene->object_pipeline = std::make_shared<PipelineConfig>(
        parseRoot(merged, base_dir, source + " (scene.pipeline)", false));
  }
  return scene;
}

PipelineConfig
parseRoot(const YAML::Node& root, const std::string& base_dir, const std::string& source,
          bool allow_scene)
{
  PipelineConfig config;
  config.source = source;
  if (root.IsNull())
    throw ConfigError(source + ": empty configuration");
  std::string model;
  YAML::Node filters, alignment, grasp, scene;
  bool has_scene = false;  // a default-constructed node tests true
  bool has_model = false;
  readSection(root, source, "top level", [&](StageParameters& p) {
    filters = p.node("filters");
    alignment = p.node("alignment");
    config.signature = p.get("signature", config.signature);
    const YAML::Node model_node = p.node("model");
    if (model_node) {
      if (!model_node.IsScalar())
        throw ConfigError("model: expected a folder path");
      model = model_node.Scalar();
      has_model = true;
    }
    grasp = p.node("grasp");
    if (allow_scene) {
      scene = p.node("scene");
      has_scene = static_cast<bool>(scene);
    }
    const YAML::Node margin = p.node("rejection_margin");
    if (margin) {
      const double value = p.get("rejection_margin", 0.0);
      if (std::isnan(value) || value == std::numeric_limits<double>::infinity())
        throw ConfigError("rejection_margin: must be finite or -.inf");
      config.rejection_margin = value;
    }
    const YAML::Node max_points = p.node("max_input_points");
    if (max_points) {
      long long value = 0;
      if (!max_points.IsScalar() || !YAML::convert<long long>::decode(max_points, value) ||
          value < 1)
        throw ConfigError("max_input_points: expected an integer >= 1, got " +
                          (max_points.IsScalar() ? "'" + max_points.Scalar() + "'"
                                                 : std::string("a sequence or map")));
      config.max_input_points = static_cast<std::size_t>(value);
    }
  });
  if (filters)
    config.filters = readFilters(filters, source);
  if (alignment)
    config.alignment = readAlignment(alignment, source);
  checkSignatureName(config.signature, source);
  if (grasp)
    config.grasp_plan = readGraspPlan(grasp, source);
  if (has_model) {
    if (model.empty())
      throw ConfigError(source + ": model: empty folder path");
    fs::path folder(model);
    if (folder.is_relative())
      folder = fs::path(base_dir) / folder;
    config.model_folder = folder.lexically_normal().string();
    while (config.model_folder.size() > 1 && config.model_folder.back() == '/')
      config.model_folder.pop_back();
  }
  if (has_scene)
    config.scene = readScene(scene, root, base_dir, source);
  return config;
}
}  // namespace

PipelineConfig
parsePipelineConfig(const std::string& yaml_text, const std::string& base_dir,
                    const std::string& source)
{
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  }
  catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's own message for this is "bad file".
    throw ConfigError(source + ": line " + std::to_string(e.mark.line + 1) +
                      ": nested too deeply (more than " + std::to_string(e.depth() - 1) +
                      " levels)");
  }
  catch (const YAML::Exception& e) {
    throw ConfigError(source + ": line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  return parseRoot(root, base_dir, source, true);
}

PipelineConfig
loadPipelineConfig(const std::string& path)
{
  std::error_code error;
  const auto size = fs::file_size(path, error);
  if (!error && size > kMaxPipelineConfigBytes)
    throw ConfigError(path + ": the pipeline configuration is " + std::to_string(size) +
                      " bytes, over the limit of " + std::to_string(kMaxPipelineConfigBytes));
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw ConfigError(path + ": cannot open the pipeline configuration");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad())
    throw ConfigError(path + ": cannot read the pipeline configuration");
  fs::path folder = fs::path(path).parent_path();
  if (folder.empty())
    folder = ".";
  return parsePipelineConfig(text.str(), folder.string(), path);
}

void
setModelFolder(PipelineConfig& config, const std::string& folder)
{
  config.model_folder = fs::absolute(folder).lexically_normal().string();
  if (config.scene && config.scene->object_pipeline) {
    auto scene = std::make_shared<SceneConfig>(*config.scene);
    auto objects = std::make_shared<PipelineConfig>(*scene->object_pipeline);
    objects->model_folder = config.model_folder;
    scene->object_pipeline = objects;
    config.scene = scene;
  }
}

std::string
defaultConfigPath()
{
  std::vector<std::string> candidates;
  if (const char* from_environment = std::getenv("PCL_GRASP_DEFAULT_CONFIG"))
    if (*from_environment)
      candidates.push_back(from_environment);
#ifdef PCL_GRASP_DEFAULT_CONFIG
  candidates.push_back(PCL_GRASP_DEFAULT_CONFIG);
#endif
  const std::string installed = installedConfigPath();
  if (!installed.empty())
    candidates.push_back(installed);
  candidates.push_back(sourceTreeConfigPath());
  for (const auto& candidate : candidates) {
    std::error_code error;
    if (fs::is_regular_file(candidate, error))
      return candidate;
  }
  return sourceTreeConfigPath();
}

}  // namespace pcl_grasp
