#pragma once

#include <pcl_grasp/io/load_options.h>
#include <pcl_grasp/pipeline/pipeline.h>
#include <pcl_grasp/pipeline/sensor_origin.h>

#include <string>

namespace pcl_grasp
{
/** What classifyFile found for one file. */
struct FileClassification
{
  PipelineResult result;
  SensorOriginSource sensor_origin_source = SensorOriginSource::none;
  io::LoadReport load;
};

/** The path a file takes through pcl_grasp_classify (and the viewer, and pcl_grasp_eval_grasps
 * --through-files): io::loadObject with options (a PCD's VIEWPOINT becomes the cloud's
 * sensor_origin_), the camera position chosen by policy, Pipeline::run. Points the loader dropped
 * for a non-finite coordinate are counted in the result's first warning. Throws what loadObject
 * and run throw. The pipeline's alignment (its up direction) is the caller's to set. */
FileClassification
classifyFile(Pipeline<pcl::PointXYZ>& pipeline, const std::string& path,
             const io::LoadOptions& options, const SensorOriginPolicy& policy = {});

}  // namespace pcl_grasp
