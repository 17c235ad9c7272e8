#pragma once
// Reading what an app printed: its non-empty lines, and one JSON line as a property tree.

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <sstream>
#include <string>
#include <vector>

namespace pcl_grasp_test
{
/** The lines of text that are not empty. */
inline std::vector<std::string>
nonEmptyLines(const std::string& text)
{
  std::vector<std::string> result;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty())
      result.push_back(line);
  return result;
}

/** One JSON document (an app's line) as a property tree; throws json_parser_error when malformed. */
inline boost::property_tree::ptree
parseJson(const std::string& text)
{
  boost::property_tree::ptree tree;
  std::istringstream in(text);
  boost::property_tree::read_json(in, tree);
  return tree;
}

}  // namespace pcl_grasp_test
