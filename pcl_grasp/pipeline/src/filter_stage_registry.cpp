#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/core/named_registry.h>
#include <pcl_grasp/filters/filter_stages.h>
#include <pcl_grasp/pipeline/filter_stage_registry.h>
#include <pcl_grasp/pipeline/pipeline_config.h>

#include <pcl/point_types.h>

#include <algorithm>
#include <limits>
#include <map>
#include <type_traits>

namespace pcl_grasp
{
namespace
{
template <typename PointT>
std::map<std::string, FilterStageFactory<PointT>>
builtInFilterStages()
{
  std::map<std::string, FilterStageFactory<PointT>> factories;
  factories["crop_box"] = [](const std::string& name, const YAML::Node& node) {
    StageParameters p(node);
    CropBoxParameters parameters;
    parameters.min_m = p.get("min_m", parameters.min_m);
    parameters.max_m = p.get("max_m", parameters.max_m);
    parameters.negative = p.get("negative", parameters.negative);
    p.finish();
    return makeCropBoxStage<PointT>(parameters, name);
  };
  factories["voxel_grid"] = [](const std::string& name, const YAML::Node& node) {
    StageParameters p(node);
    VoxelGridParameters parameters;
    parameters.leaf_size_m = p.get("leaf_size_m", parameters.leaf_size_m);
    parameters.min_points_per_voxel =
        p.get("min_points_per_voxel", parameters.min_points_per_voxel);
    p.finish();
    return makeVoxelGridStage<PointT>(parameters, name);
  };
  factories["outlier_removal"] = [](const std::string& name, const YAML::Node& node) {
    StageParameters p(node);
    OutlierRemovalParameters parameters;
    parameters.mean_k = p.get("mean_k", parameters.mean_k);
    parameters.stddev_multiplier = p.get("stddev_multiplier", parameters.stddev_multiplier);
    p.finish();
    return makeOutlierRemovalStage<PointT>(parameters, name);
  };
  // VoxelNeighbourOutlierRemoval is built for the point types of an object view only.
  if constexpr (!std::is_same_v<PointT, pcl::PointNormal>) {
    factories["voxel_neighbour_outlier_removal"] = [](const std::string& name,
                                                      const YAML::Node& node) {
      StageParameters p(node);
      VoxelNeighbourOutlierRemovalParameters parameters;
      parameters.cell_size_m = p.get("cell_size_m", parameters.cell_size_m);
      parameters.min_block_points = p.get("min_block_points", parameters.min_block_points);
      p.finish();
      return makeVoxelNeighbourOutlierRemovalStage<PointT>(parameters, name);
    };
  }
  return factories;
}

template <typename PointT>
NamedRegistry<FilterStageFactory<PointT>>&
filterStageRegistry()
{
  static NamedRegistry<FilterStageFactory<PointT>> registry(builtInFilterStages<PointT>());
  return registry;
}

std::string
describe(const YAML::Node& node)
{
  if (node.IsScalar())
    return "'" + node.Scalar() + "'";
  if (node.IsSequence())
    return "a sequence";
  if (node.IsMap())
    return "a map";
  return "null";
}

template <typename T>
T
scalarAs(const YAML::Node& node, const std::string& key, const char* expected)
{
  if (!node.IsScalar())
    throw ConfigError(key + ": expected " + expected + ", got " + describe(node));
  try {
    return node.as<T>();
  }
  catch (const YAML::Exception&) {
    throw ConfigError(key + ": expected " + expected + ", got " + describe(node));
  }
}
}  // namespace

template <typename PointT>
void
registerFilterStage(const std::string& type, FilterStageFactory<PointT> factory)
{
  if (type.empty())
    throw ParameterError("registerFilterStage: empty type name");
  if (!factory)
    throw ParameterError("registerFilterStage: null factory for '" + type + "'");
  filterStageRegistry<PointT>().add(type, std::move(factory));
}

template <typename PointT>
std::vector<std::string>
filterStageNames()
{
  return filterStageRegistry<PointT>().names();
}

template <typename PointT>
typename FilterStage<PointT>::Ptr
makeFilterStage(const std::string& type, const std::string& name, const YAML::Node& parameters)
{
  const auto factory = filterStageRegistry<PointT>().find(type);
  if (!factory)
    throw ConfigError("unknown filter stage type '" + type + "' (registered: " +
                      filterStageRegistry<PointT>().joinedNames() + ")");
  auto stage = factory(name, parameters);
  if (!stage)
    throw ConfigError("the factory of filter stage type '" + type + "' returned no stage");
  return stage;
}

namespace pipeline_detail
{
std::string
configMessage(const std::string& source, const std::string& key, const std::string& message);
}  // namespace pipeline_detail

template <typename PointT>
std::vector<typename FilterStage<PointT>::Ptr>
makeFilterStages(const std::vector<FilterStageConfig>& filters, const std::string& source)
{
  using pipeline_detail::configMessage;
  std::vector<typename FilterStage<PointT>::Ptr> stages;
  for (std::size_t i = 0; i < filters.size(); ++i) {
    const auto& entry = filters[i];
    const std::string key = "filters[" + std::to_string(i) + "] (" + entry.name + ")";
    try {
      stages.push_back(makeFilterStage<PointT>(entry.type, entry.name, entry.parameters));
    }
    catch (const ConfigError& e) {
      throw ConfigError(configMessage(source, key, e.what()));
    }
    catch (const ParameterError& e) {
      throw ConfigError(configMessage(source, key, e.what()));
    }
  }
  return stages;
}

StageParameters::StageParameters(const YAML::Node& node) : node_(node)
{
  if (node_ && !node_.IsNull() && !node_.IsMap())
    throw ConfigError("expected a map of parameters, got " + describe(node_));
}

YAML::Node
StageParameters::node(const std::string& key)
{
  read_.push_back(key);
  // Undefined (not Null): absent and `key: ~` both test false.
  const YAML::Node absent(YAML::NodeType::Undefined);
  if (!node_ || !node_.IsMap())
    return absent;
  const YAML::Node& map = node_;
  const YAML::Node value = map[key];
  if (!value || value.IsNull())
    return absent;
  return value;
}

double
StageParameters::get(const std::string& key, double fallback)
{
  const YAML::Node value = node(key);
  return value ? scalarAs<double>(value, key, "a number") : fallback;
}

float
StageParameters::get(const std::string& key, float fallback)
{
  const YAML::Node value = node(key);
  return value ? static_cast<float>(scalarAs<double>(value, key, "a number")) : fallback;
}

int
StageParameters::get(const std::string& key, int fallback)
{
  const YAML::Node value = node(key);
  return value ? scalarAs<int>(value, key, "an integer") : fallback;
}

unsigned int
StageParameters::get(const std::string& key, unsigned int fallback)
{
  const YAML::Node value = node(key);
  if (!value)
    return fallback;
  const long long parsed = scalarAs<long long>(value, key, "a non-negative integer");
  if (parsed < 0 || parsed > static_cast<long long>(std::numeric_limits<unsigned int>::max()))
    throw ConfigError(key + ": expected a non-negative integer, got " + describe(value));
  return static_cast<unsigned int>(parsed);
}

bool
StageParameters::get(const std::string& key, bool fallback)
{
  const YAML::Node value = node(key);
  return value ? scalarAs<bool>(value, key, "true or false") : fallback;
}

std::string
StageParameters::get(const std::string& key, const std::string& fallback)
{
  const YAML::Node value = node(key);
  return value ? scalarAs<std::string>(value, key, "a string") : fallback;
}

Eigen::Vector3f
StageParameters::get(const std::string& key, const Eigen::Vector3f& fallback)
{
  const YAML::Node value = node(key);
  if (!value)
    return fallback;
  if (!value.IsSequence() || value.size() != 3)
    throw ConfigError(key + ": expected a sequence of 3 numbers [x, y, z], got " +
                      describe(value));
  Eigen::Vector3f vector;
  for (std::size_t i = 0; i < 3; ++i)
    vector[static_cast<int>(i)] = static_cast<float>(
        scalarAs<double>(value[i], key + "[" + std::to_string(i) + "]", "a number"));
  return vector;
}

void
StageParameters::finish() const
{
  if (!node_ || !node_.IsMap())
    return;
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    if (std::find(read_.begin(), read_.end(), key) == read_.end()) {
      std::vector<std::string> known = read_;
      std::sort(known.begin(), known.end());
      known.erase(std::unique(known.begin(), known.end()), known.end());
      throw ConfigError("unknown key '" + key + "' (known: " + joinNames(known) + ")");
    }
  }
}

#define PCL_GRASP_INSTANTIATE_FILTER_REGISTRY(T)                                                   \
  template void registerFilterStage<T>(const std::string&, FilterStageFactory<T>);                \
  template std::vector<std::string> filterStageNames<T>();                                         \
  template FilterStage<T>::Ptr makeFilterStage<T>(const std::string&, const std::string&,          \
                                                  const YAML::Node&);                              \
  template std::vector<FilterStage<T>::Ptr> makeFilterStages<T>(                                   \
      const std::vector<FilterStageConfig>&, const std::string&);
PCL_GRASP_INSTANTIATE_FILTER_REGISTRY(pcl::PointXYZ)
PCL_GRASP_INSTANTIATE_FILTER_REGISTRY(pcl::PointXYZRGB)
PCL_GRASP_INSTANTIATE_FILTER_REGISTRY(pcl::PointNormal)

}  // namespace pcl_grasp
