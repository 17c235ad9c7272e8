#pragma once

#include <boost/program_options.hpp>

namespace pcl_grasp_apps
{
/** Parses argv into vm: the visible options, plus positional arguments stored by
 * positional_value under positional_name (at most max_positional of them; -1: any number).
 * Returns false after printing the visible options to stdout when --help was given (the app then
 * exits 0); otherwise notifies vm and returns true. Parse errors are thrown (runApp reports them). */
bool
parseCommandLine(int argc, char** argv, const boost::program_options::options_description& visible,
                 const char* positional_name,
                 const boost::program_options::value_semantic* positional_value,
                 int max_positional, boost::program_options::variables_map& vm);

}  // namespace pcl_grasp_apps
