#pragma once

#include <pcl_grasp/core/errors.h>

#include <cmath>
#include <cstddef>
#include <string>

namespace pcl_grasp_apps
{
/** --rejection-margin: a number, or "auto" (chosen by cross-validation:
 * pcl_grasp::calibrateRejectionMargin). */
struct RejectionOption
{
  bool calibrate = false;
  double margin = 0.0;
};

/** "auto", "-inf" or a number; ParameterError naming the option otherwise. */
inline RejectionOption
parseRejectionOption(const std::string& text)
{
  RejectionOption option;
  if (text == "auto") {
    option.calibrate = true;
    return option;
  }
  std::size_t used = 0;
  try {
    option.margin = std::stod(text, &used);
  }
  catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || std::isnan(option.margin) || option.margin == INFINITY)
    throw pcl_grasp::ParameterError("--rejection-margin: '" + text +
                                    "' is neither 'auto' nor a number (or -inf)");
  return option;
}

}  // namespace pcl_grasp_apps
