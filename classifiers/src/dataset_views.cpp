#include <pcl_grasp/classifiers/dataset_views.h>

#include <pcl_grasp/core/errors.h>

namespace pcl_grasp
{
DatasetViews
makeDatasetViews(const std::vector<ManifestEntry>& entries, ViewProtocol protocol,
                 const ViewProtocolParameters& parameters,
                 const std::function<void(std::size_t, std::size_t)>& progress)
{
  validateViewProtocolParameters(parameters);
  DatasetViews result;
  result.views.resize(entries.size());
  result.poses.resize(entries.size());
  for (std::size_t i = 0; i < entries.size(); ++i) {
    try {
      ViewReport report;
      result.views[i] = makeViews(loadUprightMesh(entries[i]), protocol, parameters,
                                  objectSeed(entries[i]), &report);
      result.skipped_views += report.skipped_views;
      result.poses[i] = std::move(report.poses);
    }
    catch (const InputError& error) {
      result.failures.push_back(entries[i].relative_path + ": " + error.what());
    }
    if (progress)
      progress(i + 1, entries.size());
  }
  return result;
}

DatasetViews
makeSyntheticViews(const std::vector<LabelledMesh>& objects, ViewProtocol protocol,
                   const ViewProtocolParameters& parameters)
{
  validateViewProtocolParameters(parameters);
  DatasetViews result;
  for (const auto& object : objects) {
    ManifestEntry key;
    key.relative_path = object.name;
    ViewReport report;
    result.views.push_back(
        makeViews(object.mesh, protocol, parameters, objectSeed(key), &report));
    result.skipped_views += report.skipped_views;
  }
  return result;
}

std::vector<std::string>
manifestNames(const std::vector<ManifestEntry>& entries)
{
  std::vector<std::string> names;
  names.reserve(entries.size());
  for (const auto& entry : entries)
    names.push_back(entry.relative_path);
  return names;
}

}  // namespace pcl_grasp
