#include <pcl_grasp_ros/error_throttle.h>

namespace pcl_grasp_ros
{
bool
ErrorThrottle::admit(const std::string& kind, double now_s, std::size_t& suppressed)
{
  const auto found = kinds_.find(kind);
  if (found == kinds_.end()) {
    kinds_.emplace(kind, KindState{now_s, 0});
    suppressed = 0;
    return true;
  }
  KindState& state = found->second;
  if (period_s_ > 0.0 && now_s - state.last_logged_s < period_s_) {
    ++state.suppressed;
    return false;
  }
  suppressed = state.suppressed;
  state = KindState{now_s, 0};
  return true;
}

}  // namespace pcl_grasp_ros
