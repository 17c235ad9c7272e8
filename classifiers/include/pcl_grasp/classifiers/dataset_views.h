#pragma once

#include <pcl_grasp/classifiers/feature_table.h>
#include <pcl_grasp/classifiers/object_views.h>
#include <pcl_grasp/classifiers/synthetic_training_set.h>
#include <pcl_grasp/io/dataset_manifest.h>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace pcl_grasp
{
/** The views of every object of a manifest under one protocol. */
struct DatasetViews
{
  ObjectViews views;  ///< views[i]: the clouds of entries[i] (empty if it failed to load)
  std::vector<std::vector<ViewPose>> poses;  ///< poses[i][v]: how views[i][v] was made
  std::vector<std::string> failures;  ///< "<relative path>: <message>" per object that failed
  std::size_t skipped_views = 0;      ///< partial views given up (too few points)
};

/** Loads each entry's mesh upright in metres (loadUprightMesh) and makes its views (makeViews with
 * objectSeed(entry)), so that an object always gets the same views whatever else is listed.
 * An object that cannot be loaded is listed in failures with its message and gets no views.
 * progress, if given, is called after each object with (done, total). */
DatasetViews
makeDatasetViews(const std::vector<ManifestEntry>& entries, ViewProtocol protocol,
                 const ViewProtocolParameters& parameters,
                 const std::function<void(std::size_t, std::size_t)>& progress = {});

/** The views of generated objects (makeViews, seeded by each object's name). */
DatasetViews
makeSyntheticViews(const std::vector<LabelledMesh>& objects, ViewProtocol protocol,
                   const ViewProtocolParameters& parameters);

/** The relative paths of entries, in order (the object names of a FeatureTable). */
std::vector<std::string>
manifestNames(const std::vector<ManifestEntry>& entries);

}  // namespace pcl_grasp
