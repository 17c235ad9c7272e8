#include <pcl_grasp/classifiers/feature_table.h>

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/filters/filter_stages.h>
#include <pcl_grasp/filters/upright_alignment.h>

#include <chrono>
#include <sstream>
#include <unordered_set>

namespace pcl_grasp
{
FeatureTable
FeatureTable::subset(const std::vector<std::size_t>& objects) const
{
  const std::unordered_set<std::size_t> wanted(objects.begin(), objects.end());
  FeatureTable result;
  result.entry_names = entry_names;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (wanted.count(object[i]) == 0)
      continue;
    result.rows.push_back(rows[i]);
    result.object.push_back(object[i]);
    result.labels.push_back(labels[i]);
  }
  return result;
}

void
FeatureTable::append(const FeatureTable& other)
{
  if (!rows.empty() && entry_names != other.entry_names)
    throw InputError("FeatureTable: cannot append rows of a different signature");
  if (rows.empty())
    entry_names = other.entry_names;
  rows.insert(rows.end(), other.rows.begin(), other.rows.end());
  object.insert(object.end(), other.object.begin(), other.object.end());
  labels.insert(labels.end(), other.labels.begin(), other.labels.end());
  failures.insert(failures.end(), other.failures.begin(), other.failures.end());
  compute_microseconds += other.compute_microseconds;
}

pcl::PointCloud<pcl::PointXYZ>
alignForSignature(const pcl::PointCloud<pcl::PointXYZ>& table_frame_cloud)
{
  UprightAlignment<pcl::PointXYZ> alignment;
  UprightAlignmentParameters parameters;
  parameters.up = Eigen::Vector3f::UnitZ();
  parameters.normalize_yaw = true;
  alignment.setParameters(parameters);
  alignment.setInputCloud(table_frame_cloud.makeShared());
  pcl::PointCloud<pcl::PointXYZ> aligned;
  alignment.filter(aligned);
  return aligned;
}

std::string
ViewPreprocessing::toString() const
{
  std::ostringstream out;
  out.imbue(std::locale::classic());
  if (!stages.empty()) {
    out << "filters=" << stages_source << " (";
    for (std::size_t i = 0; i < stages.size(); ++i)
      out << (i ? ", " : "") << stages[i]->name();
    out << ")";
    return out.str();
  }
  out << "voxel_leaf_m=" << voxel_leaf_m << " outlier_mean_k=" << outlier_mean_k
      << " outlier_stddev=" << outlier_stddev;
  return out.str();
}

pcl::PointCloud<pcl::PointXYZ>
prepareForSignature(const pcl::PointCloud<pcl::PointXYZ>& table_frame_cloud,
                    const ViewPreprocessing& preprocessing)
{
  auto cloud = table_frame_cloud.makeShared();
  if (!preprocessing.stages.empty()) {
    if (preprocessing.voxel_leaf_m > 0.f || preprocessing.outlier_mean_k > 0)
      throw ParameterError("ViewPreprocessing: filter stages (" + preprocessing.stages_source +
                           ") replace voxel_leaf_m and outlier_mean_k; set one or the other");
    for (const auto& stage : preprocessing.stages) {
      auto filtered = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
      stage->apply(cloud, *filtered);
      cloud = filtered;
    }
    return alignForSignature(*cloud);
  }
  if (preprocessing.voxel_leaf_m > 0.f) {
    VoxelGridParameters parameters;
    parameters.leaf_size_m = preprocessing.voxel_leaf_m;
    auto filtered = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    makeVoxelGridStage<pcl::PointXYZ>(parameters)->apply(cloud, *filtered);
    cloud = filtered;
  }
  if (preprocessing.outlier_mean_k > 0) {
    OutlierRemovalParameters parameters;
    parameters.mean_k = preprocessing.outlier_mean_k;
    parameters.stddev_multiplier = preprocessing.outlier_stddev;
    auto filtered = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    makeOutlierRemovalStage<pcl::PointXYZ>(parameters)->apply(cloud, *filtered);
    cloud = filtered;
  }
  return alignForSignature(*cloud);
}

FeatureTable
computeFeatureTable(const ObjectViews& views, const std::vector<std::string>& labels,
                    const std::vector<std::string>& object_names, SignatureEstimator& signature,
                    const ViewPreprocessing& preprocessing)
{
  if (views.size() != labels.size() || views.size() != object_names.size())
    throw InputError("computeFeatureTable: " + std::to_string(views.size()) + " objects but " +
                     std::to_string(labels.size()) + " labels and " +
                     std::to_string(object_names.size()) + " names");
  FeatureTable table;
  table.entry_names = signature.entryNames();
  for (std::size_t i = 0; i < views.size(); ++i) {
    for (std::size_t k = 0; k < views[i].size(); ++k) {
      try {
        const auto aligned = prepareForSignature(views[i][k], preprocessing);
        const auto start = std::chrono::steady_clock::now();
        std::vector<float> row = signature.compute(aligned);
        table.compute_microseconds +=
            std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
                .count();
        table.rows.push_back(std::move(row));
        table.object.push_back(i);
        table.labels.push_back(labels[i]);
      }
      catch (const InputError& error) {
        table.failures.push_back(object_names[i] + " view " + std::to_string(k) + ": " +
                                 error.what());
      }
    }
  }
  return table;
}

}  // namespace pcl_grasp
