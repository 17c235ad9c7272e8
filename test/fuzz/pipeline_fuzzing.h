#pragma once

#include <pcl_grasp/classifiers/model_bundle.h>
#include <pcl_grasp/pipeline/pipeline_config.h>
#include <pcl_grasp/pipeline/pipeline_result.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace pcl_grasp
{
namespace fuzz
{
/** The shipped models/default bundle's classifier, loaded once. */
OneVsRestSvm::ConstPtr shippedClassifier();

/** The signature configuration that classifier was trained on. */
const std::string& shippedSignatureConfiguration();

/** The shipped models/default/pipeline.yaml, parsed once. */
const PipelineConfig& shippedConfig();

/** A generated mug sampled into 1500 points (seed 1), made once. */
pcl::PointCloud<pcl::PointXYZ>::ConstPtr mugCloud();

/** Aborts unless result keeps PipelineResult's promises: a label that is a class or "unknown",
 * one finite margin per class, finite timings, a point count that only shrinks, and - when there
 * is a grasp - a finite position, an orthonormal right-handed frame and a finite width in
 * [0, the gripper's max opening]. */
void checkPipelineResult(const PipelineResult& result, std::size_t input_points,
                         double max_opening, const char* target);

}  // namespace fuzz
}  // namespace pcl_grasp
