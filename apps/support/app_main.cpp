#include "app_main.h"

#include <pcl_grasp/core/errors.h>

#include <boost/program_options/errors.hpp>

#include <iostream>

namespace pcl_grasp_apps
{
int
runApp(const std::string& app_name, const std::function<int()>& body)
{
  try {
    return body();
  }
  catch (const boost::program_options::error& e) {
    std::cerr << app_name << ": error: " << e.what() << " (see --help)" << std::endl;
    return 2;
  }
  catch (const std::exception& e) {
    std::cerr << app_name << ": error: " << e.what() << std::endl;
    return 1;
  }
}

}  // namespace pcl_grasp_apps
