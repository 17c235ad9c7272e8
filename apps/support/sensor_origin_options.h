#pragma once

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/io/load_options.h>
#include <pcl_grasp/pipeline/sensor_origin.h>

#include <boost/program_options.hpp>

#include <string>

namespace pcl_grasp_apps
{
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
        "no-sensor-origin", po::bool_switch(&policy_.ignore_file),
        "plan as if the camera position were unknown (ignores a PCD's VIEWPOINT)");
  }

  /** After the command line is parsed: the policy. Throws ParameterError for both options, or a
   * --sensor-origin that is not three finite numbers. */
  const pcl_grasp::SensorOriginPolicy&
  policy()
  {
    if (policy_.ignore_file && !text_.empty())
      throw pcl_grasp::ParameterError("--sensor-origin and --no-sensor-origin exclude each other");
    if (!text_.empty())
      policy_.given = pcl_grasp::io::parseVector3(text_, "--sensor-origin");
    return policy_;
  }

private:
  std::string text_;
  pcl_grasp::SensorOriginPolicy policy_;
};

}  // namespace pcl_grasp_apps
