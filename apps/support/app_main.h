#pragma once

#include <functional>
#include <string>

namespace pcl_grasp_apps
{
/** Runs an app's body and turns every exception into one line on stderr and exit code 1:
 * "<app>: error: <message>". Boost.Program_options errors (bad flags) give exit code 2. */
int runApp(const std::string& app_name, const std::function<int()>& body);

}  // namespace pcl_grasp_apps
