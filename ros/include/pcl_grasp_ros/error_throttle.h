#pragma once

#include <cstddef>
#include <map>
#include <string>

namespace pcl_grasp_ros
{
/** At most one log line per kind of problem per period: a camera sending 30 bad frames a second
 * gets one line a period for each thing wrong with them (not one per frame, and a second kind of
 * problem is not hidden behind the first, as ROS_ERROR_THROTTLE's one timer per call site would
 * hide it). Times are seconds on any monotonic clock. */
class ErrorThrottle
{
public:
  /** period_s <= 0 logs every problem. */
  explicit ErrorThrottle(double period_s = 5.0) : period_s_(period_s) {}

  /** True if a problem of this kind seen at now_s should be logged; suppressed is then set to how
   * many of its kind were held back since the last one logged. */
  bool
  admit(const std::string& kind, double now_s, std::size_t& suppressed);

  double
  getPeriod() const
  {
    return period_s_;
  }

private:
  struct KindState
  {
    double last_logged_s = 0.0;
    std::size_t suppressed = 0;
  };
  double period_s_;
  std::map<std::string, KindState> kinds_;
};

}  // namespace pcl_grasp_ros
