#pragma once

#include <pcl_grasp/io/json_writer.h>

#include <string>
#include <vector>

namespace pcl_grasp_apps
{
using pcl_grasp::io::jsonBool;
using pcl_grasp::io::jsonNumber;
using pcl_grasp::io::jsonString;

template <typename T, typename F>
std::string
jsonArray(const std::vector<T>& values, F format)
{
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i)
    out += (i ? "," : "") + format(values[i]);
  return out + "]";
}

}  // namespace pcl_grasp_apps
