#pragma once

#include <pcl_grasp/filters/filter_stage.h>

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

namespace pcl_grasp
{
/** Builds a filter stage named `name` from the parameters of its configuration entry (a YAML map
 * of every key but `type` and `name`; an empty map when none are given). A factory reads its
 * parameters with StageParameters (which throws ConfigError naming the key) and may throw
 * ParameterError for values out of range; the pipeline adds the file and entry to either. */
template <typename PointT>
using FilterStageFactory =
    std::function<typename FilterStage<PointT>::Ptr(const std::string& name,
                                                    const YAML::Node& parameters)>;

/** Adds (or replaces) a filter stage type for one point type, so that a pipeline configuration can
 * name it under `filters: - type: <type>`. Built in for pcl::PointXYZ, pcl::PointXYZRGB and
 * pcl::PointNormal: "crop_box", "voxel_grid", "outlier_removal"; for pcl::PointXYZ and pcl::PointXYZRGB
 * also "voxel_neighbour_outlier_removal". Throws ParameterError for an
 * empty type or a null factory. Safe to call from several threads. */
template <typename PointT>
void
registerFilterStage(const std::string& type, FilterStageFactory<PointT> factory);

/** Registered types for PointT, sorted. */
template <typename PointT>
std::vector<std::string>
filterStageNames();

/** A new stage of the given type. Throws ConfigError naming the unknown type and listing the known
 * ones; whatever the factory throws otherwise. */
template <typename PointT>
typename FilterStage<PointT>::Ptr
makeFilterStage(const std::string& type, const std::string& name, const YAML::Node& parameters);

struct FilterStageConfig;

/** The stages of a configuration's `filters:` list, in order, built as Pipeline builds them (so a
 * caller that filters views itself, as training does, runs exactly the shipped filters). Throws
 * ConfigError "<source>: filters[<i>] (<name>): ..." for an unknown type or bad parameters. */
template <typename PointT>
std::vector<typename FilterStage<PointT>::Ptr>
makeFilterStages(const std::vector<FilterStageConfig>& filters, const std::string& source);

/** Reads a stage's parameter map with type checks: every get names the key in its ConfigError,
 * and finish() rejects keys nobody read (a misspelt parameter is an error, not a silent default).
 *
 * \code
 * pcl_grasp::StageParameters p(node);
 * VoxelGridParameters v;
 * v.leaf_size_m = p.get("leaf_size_m", v.leaf_size_m);
 * p.finish();
 * \endcode */
class StageParameters
{
public:
  /** Throws ConfigError if node is neither null nor a map. */
  explicit StageParameters(const YAML::Node& node);

  /** The value of key, or fallback if absent. ConfigError "<key>: expected <type>, got '<text>'"
   * for a value of the wrong type. */
  double
  get(const std::string& key, double fallback);
  float
  get(const std::string& key, float fallback);
  int
  get(const std::string& key, int fallback);
  unsigned int
  get(const std::string& key, unsigned int fallback);
  bool
  get(const std::string& key, bool fallback);
  std::string
  get(const std::string& key, const std::string& fallback);
  std::string
  get(const std::string& key, const char* fallback)
  {
    return get(key, std::string(fallback));
  }
  /** A sequence of exactly 3 numbers. */
  Eigen::Vector3f
  get(const std::string& key, const Eigen::Vector3f& fallback);

  /** The raw node of key, marked as read; undefined (false in a test) if absent or null. */
  YAML::Node
  node(const std::string& key);

  /** Throws ConfigError "unknown key '<k>' (known: a, b)" for any key no get() asked for. */
  void
  finish() const;

private:
  YAML::Node node_;
  std::vector<std::string> read_;
};

}  // namespace pcl_grasp
