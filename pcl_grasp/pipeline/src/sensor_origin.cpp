#include <pcl_grasp/pipeline/sensor_origin.h>

namespace pcl_grasp
{
const char*
toString(SensorOriginSource source)
{
  switch (source) {
  case SensorOriginSource::file:
    return "file";
  case SensorOriginSource::option:
    return "option";
  case SensorOriginSource::none:
    break;
  }
  return "none";
}

ChosenSensorOrigin
chooseSensorOrigin(const SensorOriginPolicy& policy, const Eigen::Vector3f& cloud_origin,
                   double scale_to_m)
{
  if (policy.given)
    return {static_cast<float>(scale_to_m) * *policy.given, SensorOriginSource::option};
  if (!policy.ignore_file && cloud_origin.allFinite() && !cloud_origin.isZero(0.f))
    return {cloud_origin, SensorOriginSource::file};
  return {};
}

}  // namespace pcl_grasp
