#include <pcl_grasp/segmentation/impl/tabletop_object_extraction.hpp>

#include <pcl/point_types.h>

#include <cstdint>
#include <unordered_map>

namespace pcl_grasp
{
namespace tabletop_detail
{
bool
closerThan(const std::vector<Eigen::Vector3f>& a, const std::vector<Eigen::Vector3f>& b,
           float distance)
{
  if (a.empty() || b.empty() || !(distance > 0.f))
    return false;
  const std::vector<Eigen::Vector3f>& grid_points = a.size() < b.size() ? a : b;
  const std::vector<Eigen::Vector3f>& queries = a.size() < b.size() ? b : a;
  const auto cell = [distance](const Eigen::Vector3f& p) {
    return Eigen::Vector3i((p / distance).array().floor().cast<int>());
  };
  // 21 bits per axis: cells of a few centimetres over +-40 km.
  const auto key = [](const Eigen::Vector3i& c) {
    const auto part = [](int x) { return static_cast<std::uint64_t>(x + (1 << 20)) & 0x1fffff; };
    return part(c.x()) << 42 | part(c.y()) << 21 | part(c.z());
  };
  std::unordered_map<std::uint64_t, std::vector<int>> grid;
  grid.reserve(grid_points.size());
  for (std::size_t i = 0; i < grid_points.size(); ++i)
    grid[key(cell(grid_points[i]))].push_back(static_cast<int>(i));
  const float squared = distance * distance;
  for (const auto& q : queries) {
    const Eigen::Vector3i c = cell(q);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const auto found = grid.find(key(c + Eigen::Vector3i(dx, dy, dz)));
          if (found == grid.end())
            continue;
          for (const int i : found->second)
            if ((grid_points[i] - q).squaredNorm() < squared)
              return true;
        }
  }
  return false;
}
}  // namespace tabletop_detail

template class TabletopObjectExtraction<pcl::PointXYZ>;
template class TabletopObjectExtraction<pcl::PointXYZRGBA>;

}  // namespace pcl_grasp
