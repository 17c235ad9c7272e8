#pragma once

#include <pcl_grasp/pipeline/pipeline_result.h>
#include <pcl_grasp/pipeline/result_json.h>

namespace pcl_grasp_python
{
/** pcl_grasp.Result: what Pipeline.classify found, and where its sensor origin came from (for
 * the JSON line's "sensor_origin_source"). */
struct PythonResult
{
  pcl_grasp::PipelineResult result;
  pcl_grasp::SensorOriginSource sensor_origin_source = pcl_grasp::SensorOriginSource::none;
};

}  // namespace pcl_grasp_python
