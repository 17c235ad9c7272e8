#pragma once

#include <pcl_grasp/features/signature_estimator.h>
#include <pcl_grasp/filters/filter_stage.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstddef>
#include <string>
#include <vector>

namespace pcl_grasp
{
/** Signature rows of many views of many objects, with the object each row came from, so that a
 * split by object (and dup group) can pick rows for training and testing. */
struct FeatureTable
{
  std::vector<std::string> entry_names;
  std::vector<std::vector<float>> rows;
  /** Index of the object (into the caller's object list) of each row. */
  std::vector<std::size_t> object;
  /** Label of each row: its object's label. */
  std::vector<std::string> labels;
  /** Views the signature could not be computed on ("<object> view <k>: <message>"). */
  std::vector<std::string> failures;
  /** Microseconds spent in SignatureEstimator::compute, summed over the rows. */
  double compute_microseconds = 0.0;

  /** The rows of the given objects (any order; duplicates ignored), in table order. */
  FeatureTable
  subset(const std::vector<std::size_t>& objects) const;

  /** Appends other's rows; throws InputError if the entry names differ. */
  void
  append(const FeatureTable& other);
};

/** The views of each object, in the frame the classifier sees (see alignForSignature). */
using ObjectViews = std::vector<std::vector<pcl::PointCloud<pcl::PointXYZ>>>;

/** Filters run on every view before alignment, as a pipeline's filter stages would: a training
 * view must look like what the pipeline hands the signature at run time. Either the stages of a
 * pipeline configuration's `filters:` list (makeFilterStages), or the two steps below (zero turns
 * a step off); not both. */
struct ViewPreprocessing
{
  float voxel_leaf_m = 0.f;         ///< VoxelGrid leaf (m); 0: off
  int outlier_mean_k = 0;           ///< StatisticalOutlierRemoval neighbours; 0: off
  double outlier_stddev = 2.0;      ///< StatisticalOutlierRemoval multiplier
  /** Run in order instead of the two steps above when not empty. */
  std::vector<FilterStage<pcl::PointXYZ>::Ptr> stages;
  /** Where the stages came from (the configuration file), for toString. */
  std::string stages_source;

  /** "voxel_leaf_m=0.003 outlier_mean_k=20 outlier_stddev=2", or "filters=<stages_source>
   * (<stage names>)", for bundle metadata. */
  std::string
  toString() const;
};

/** The preprocessing steps, then alignForSignature. Throws ParameterError when both stages and
 * voxel_leaf_m or outlier_mean_k are set. */
pcl::PointCloud<pcl::PointXYZ>
prepareForSignature(const pcl::PointCloud<pcl::PointXYZ>& table_frame_cloud,
                    const ViewPreprocessing& preprocessing);

/** Brings a cloud in a table frame (+Z up) into the frame the signatures expect: UprightAlignment
 * with up +Z and normalize_yaw (base on z = 0, centred on Z, principal horizontal axis along X). */
pcl::PointCloud<pcl::PointXYZ>
alignForSignature(const pcl::PointCloud<pcl::PointXYZ>& table_frame_cloud);

/** One row per view that the signature accepts: views[i][k] becomes a row of object i with label
 * labels[i]. The views are prepared with prepareForSignature first. A view the signature rejects
 * (InputError) is listed in failures and left out; other errors propagate. Throws InputError if
 * views and labels differ in size. */
FeatureTable
computeFeatureTable(const ObjectViews& views, const std::vector<std::string>& labels,
                    const std::vector<std::string>& object_names, SignatureEstimator& signature,
                    const ViewPreprocessing& preprocessing = {});

}  // namespace pcl_grasp
