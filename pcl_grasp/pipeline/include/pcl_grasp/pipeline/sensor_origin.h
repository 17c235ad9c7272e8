#pragma once

#include <Eigen/Core>

#include <optional>

namespace pcl_grasp
{
/** Where the camera position a result was planned with came from. */
enum class SensorOriginSource
{
  file,    ///< the input file's own (a PCD's VIEWPOINT, loaded into the cloud's sensor_origin_)
  option,  ///< given by the caller (an app's --sensor-origin, Classify::setSensorOrigin, ...)
  none     ///< not known
};

/** "file", "option" or "none". */
const char*
toString(SensorOriginSource source);

/** Which camera position a cloud loaded from a file is planned with: given (in the file's frame
 * and units) if set; else the file's own unless ignore_file; else none. */
struct SensorOriginPolicy
{
  std::optional<Eigen::Vector3f> given;
  bool ignore_file = false;
};

/** A camera position and where it came from. */
struct ChosenSensorOrigin
{
  std::optional<Eigen::Vector3f> origin;  ///< in the loaded cloud's frame, metres
  SensorOriginSource source = SensorOriginSource::none;
};

/** The policy applied to a cloud loaded with scale_to_m: given is scaled to metres; the cloud's
 * sensor_origin_ (cloud_origin) counts as the file's unless it is (0, 0, 0), PCL's "not set", or
 * not finite. */
ChosenSensorOrigin
chooseSensorOrigin(const SensorOriginPolicy& policy, const Eigen::Vector3f& cloud_origin,
                   double scale_to_m);

}  // namespace pcl_grasp
