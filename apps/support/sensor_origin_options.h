#pragma once

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/io/load_options.h>
#include <pcl_grasp/pipeline/result_json.h>

#include <pcl/point_cloud.h>

#include <boost/program_options.hpp>

#include <Eigen/Core>

#include <optional>
#include <string>

namespace pcl_grasp_apps
{
/** The camera position a file's grasp is planned with, and where it came from. */
struct ChosenSensorOrigin
{
  std::optional<Eigen::Vector3f> origin;  ///< in the loaded cloud's frame, metres
  pcl_grasp::SensorOriginSource source = pcl_grasp::SensorOriginSource::none;
};

/** --sensor-origin x,y,z and --no-sensor-origin, for the apps that plan grasps on files. */
class SensorOriginOptions
{
public:
  void
  add(boost::program_options::options_description& options)
  {
    namespace po = boost::program_options;
    options.add_options()(
        "sensor-origin", po::value(&text_),
        "the camera position x,y,z in the file's frame and units (overrides a PCD's VIEWPOINT)")(
        "no-sensor-origin", po::bool_switch(&none_),
        "plan as if the camera position were unknown (ignores a PCD's VIEWPOINT)");
  }

  /** After the command line is parsed: ParameterError for both options or a --sensor-origin that
   * is not three finite numbers. */
  void
  validate()
  {
    if (none_ && !text_.empty())
      throw pcl_grasp::ParameterError("--sensor-origin and --no-sensor-origin exclude each other");
    if (!text_.empty())
      given_ = pcl_grasp::io::parseVector3(text_, "--sensor-origin");
  }

  /** For a cloud loaded from a file in units scale_to_m (its points already in metres): the
   * option's position (scaled to metres), else the cloud's sensor_origin_ (a PCD's VIEWPOINT)
   * unless it is zero or --no-sensor-origin was given, else none. */
  template <typename PointT>
  ChosenSensorOrigin
  choose(const pcl::PointCloud<PointT>& cloud, double scale_to_m) const
  {
    using pcl_grasp::SensorOriginSource;
    if (given_)
      return {static_cast<float>(scale_to_m) * *given_, SensorOriginSource::option};
    const Eigen::Vector3f in_file = cloud.sensor_origin_.template head<3>();
    if (!none_ && !in_file.isZero(0.f) && in_file.allFinite())
      return {in_file, SensorOriginSource::file};
    return {};
  }

private:
  std::string text_;
  bool none_ = false;
  std::optional<Eigen::Vector3f> given_;
};

}  // namespace pcl_grasp_apps
