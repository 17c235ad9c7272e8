#include "command_line.h"

#include <iostream>

namespace pcl_grasp_apps
{
namespace po = boost::program_options;

bool
parseCommandLine(int argc, char** argv, const po::options_description& visible,
                 const char* positional_name, const po::value_semantic* positional_value,
                 int max_positional, po::variables_map& vm)
{
  po::options_description hidden;
  hidden.add_options()(positional_name, positional_value);
  po::options_description all_options;
  all_options.add(visible).add(hidden);
  po::positional_options_description positional;
  positional.add(positional_name, max_positional);
  po::store(po::command_line_parser(argc, argv).options(all_options).positional(positional).run(),
            vm);
  if (vm.count("help")) {
    std::cout << visible << std::endl;
    return false;
  }
  po::notify(vm);
  return true;
}

}  // namespace pcl_grasp_apps
