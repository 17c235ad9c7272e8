#pragma once

#include <cstddef>
#include <iostream>
#include <string>

namespace pcl_grasp_apps
{
/** A one-line progress bar on stderr ("label [=====     ] 12/40"), redrawn in place. Silent when
 * disabled (--quiet), so that logs of scripted runs stay readable. */
class ProgressBar
{
public:
  explicit ProgressBar(bool enabled = true) : enabled_(enabled) {}

  void
  update(const std::string& label, std::size_t done, std::size_t total)
  {
    if (!enabled_ || total == 0)
      return;
    constexpr std::size_t width = 30;
    const std::size_t filled = done * width / total;
    std::cerr << '\r' << label << " [" << std::string(filled, '=')
              << std::string(width - filled, ' ') << "] " << done << '/' << total << "   "
              << std::flush;
    if (done == total)
      std::cerr << '\n';
  }

private:
  bool enabled_;
};

}  // namespace pcl_grasp_apps
