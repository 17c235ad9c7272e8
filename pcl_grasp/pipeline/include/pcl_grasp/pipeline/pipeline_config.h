#pragma once

#include <pcl_grasp/filters/upright_alignment.h>
#include <pcl_grasp/grasping/grasp_planner.h>

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace pcl_grasp
{
struct SceneConfig;

/** One entry of `filters:`: a registered stage type (filter_stage_registry.h), the name it is
 * reported under (timings, messages; default: the type), and its parameters (a YAML map of every
 * other key of the entry). */
struct FilterStageConfig
{
  std::string type;
  std::string name;
  YAML::Node parameters;
};

/** Everything a Pipeline is built from; the file format is in docs/pipeline.md.
 *
 * \code
 * filters:
 *   - type: voxel_grid
 *     leaf_size_m: 0.003
 * alignment: {up: [0, 0, 1], normalize_yaw: true}
 * signature: ours
 * model: .
 * \endcode */
struct PipelineConfig
{
  /** Run in order, before the alignment. Default: none. */
  std::vector<FilterStageConfig> filters;
  /** The frame the signature and the grasp estimators see. Default: up +Z, normalize_yaw true
   * (what the bundles are trained with: alignForSignature). */
  UprightAlignmentParameters alignment = defaultAlignment();
  /** makeSignatureEstimator name, e.g. "ours" or "ours+esf". Default "ours". */
  std::string signature = "ours";
  /** The model bundle folder, absolute (the file's `model:` resolved against the file's folder).
   * Empty: no classifier (Pipeline then needs setClassifier). */
  std::string model_folder;
  /** Strategies per class and the gripper; classes not listed keep GraspPlan::defaults(). */
  GraspPlan grasp_plan = GraspPlan::defaults();
  /** Replaces the bundle's rejection_margin when set. */
  std::optional<double> rejection_margin;
  /** Most points Pipeline::run accepts in one cloud (InputError beyond it); >= 1. */
  std::size_t max_input_points = 10'000'000;
  /** The `scene:` section (ScenePipeline: table, objects, collision check, and the object
   * pipeline for a frame's objects); null when the file has none (ScenePipeline then uses
   * SceneConfig's defaults and this configuration as the object pipeline). */
  std::shared_ptr<const SceneConfig> scene;
  /** The file it came from (or the name given to parsePipelineConfig), for messages. */
  std::string source = "<config>";

  static UprightAlignmentParameters
  defaultAlignment()
  {
    UprightAlignmentParameters parameters;
    parameters.normalize_yaw = true;
    return parameters;
  }
};

/** Largest pipeline configuration file loadPipelineConfig reads (1 MiB; the shipped one is 2 KB). */
constexpr std::size_t kMaxPipelineConfigBytes = 1u << 20;

/** Reads a pipeline configuration file; model: is resolved against the file's folder. Throws
 * ConfigError "<path>: ..." for a missing or unreadable file, one over kMaxPipelineConfigBytes,
 * and everything parsePipelineConfig throws. */
PipelineConfig
loadPipelineConfig(const std::string& path);

/** Parses a configuration from text; a relative model: is resolved against base_dir. Every
 * filter's parameters are checked by building the stage once (for the first point type that
 * registers it), and the signature and grasp strategy names against their registries.
 *
 * Throws ConfigError "<source>: <key>: <problem>" for YAML syntax errors (with line; also
 * collections nested deeper than yaml-cpp 0.7 allows, 499 levels), an unknown key (listing the
 * known ones), a value of the wrong type, an unknown filter type, signature or strategy (listing
 * the registered names) or a parameter out of range. */
PipelineConfig
parsePipelineConfig(const std::string& yaml_text, const std::string& base_dir,
                    const std::string& source = "<config>");

/** Points config at the model bundle in folder (made absolute), for its own objects and for the
 * objects of its scene section's pipeline alike (what --model does in the apps, the node and the
 * Python module). */
void
setModelFolder(PipelineConfig& config, const std::string& folder);

/** The shipped configuration, models/default/pipeline.yaml: the first that exists of
 * $PCL_GRASP_DEFAULT_CONFIG, <prefix>/share/pcl_grasp/models/default/pipeline.yaml (next to the
 * installed library) and the source tree's models/default/pipeline.yaml; if none exists, the
 * source tree's path (so that the error names it). */
std::string
defaultConfigPath();

}  // namespace pcl_grasp
