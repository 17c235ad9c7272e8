#include <pcl_grasp/io/object_loader.h>
#include <pcl_grasp/pipeline/file_classification.h>

namespace pcl_grasp
{
FileClassification
classifyFile(Pipeline<pcl::PointXYZ>& pipeline, const std::string& path,
             const io::LoadOptions& options, const SensorOriginPolicy& policy)
{
  FileClassification out;
  const auto cloud = io::loadObject<pcl::PointXYZ>(path, options, &out.load);
  const ChosenSensorOrigin sensor =
      chooseSensorOrigin(policy, cloud->sensor_origin_.head<3>(), options.scale_to_m);
  out.sensor_origin_source = sensor.source;
  out.result = pipeline.run(cloud, sensor.origin);
  if (out.load.dropped_non_finite > 0)
    out.result.warnings.insert(out.result.warnings.begin(),
                               std::to_string(out.load.dropped_non_finite) +
                                   " points with a NaN or infinite coordinate were dropped");
  return out;
}

}  // namespace pcl_grasp
