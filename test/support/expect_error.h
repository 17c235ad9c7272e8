#pragma once

#include <pcl_grasp/core/errors.h>

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

namespace pcl_grasp_test
{
/** Runs run() expecting a ParameterError whose message names every one of words. */
inline void
expectParameterError(const std::function<void()>& run, const std::vector<std::string>& words)
{
  try {
    run();
    ADD_FAILURE() << "no ParameterError";
  }
  catch (const pcl_grasp::ParameterError& e) {
    for (const auto& word : words)
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos)
          << "'" << word << "' not in: " << e.what();
  }
}

}  // namespace pcl_grasp_test
