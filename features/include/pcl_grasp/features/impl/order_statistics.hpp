#pragma once

// Order statistics near either end of many values, shared by the shape-signature features.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace pcl_grasp
{
namespace order_statistics
{
/** The k-th and (k + 1)-th smallest of values (the k-th twice if it is the last), the values
 * std::nth_element and std::min_element give. For many values, a sorted strided sample picks a
 * threshold past which the two lie (checked by counting) and only the values past it are
 * selected, so a quantile near either end costs one pass instead of a full selection. */
inline std::pair<double, double>
orderPair(const std::vector<double>& values, std::size_t k, std::vector<double>& scratch)
{
  const std::size_t n = values.size();
  const auto pairOf = [](std::vector<double>& v, std::size_t rank) {
    std::nth_element(v.begin(), v.begin() + rank, v.end());
    const double below = v[rank];
    const double above =
        rank + 1 < v.size() ? *std::min_element(v.begin() + rank + 1, v.end()) : below;
    return std::make_pair(below, above);
  };
  constexpr std::size_t kSample = 256;
  if (n >= 8 * kSample) {
    std::array<double, kSample> sample;
    const std::size_t stride = n / kSample;
    for (std::size_t i = 0; i < kSample; ++i)
      sample[i] = values[i * stride];
    std::sort(sample.begin(), sample.end());
    const bool low_side = k < n / 2;
    // Fraction of the values the tail must hold, and a sample rank past it by several standard
    // deviations of a sample quantile.
    const double needed = low_side ? static_cast<double>(k + 2) / static_cast<double>(n)
                                   : static_cast<double>(n - k) / static_cast<double>(n);
    const auto j = static_cast<std::size_t>(std::ceil(needed * kSample) + 4.0 +
                                            3.0 * std::sqrt(needed * kSample));
    if (j < kSample) {
      scratch.clear();
      if (low_side) {
        const double threshold = sample[j];
        for (const double v : values)
          if (v <= threshold)
            scratch.push_back(v);
        if (scratch.size() >= std::min(n, k + 2))
          return pairOf(scratch, k);
      }
      else {
        const double threshold = sample[kSample - 1 - j];
        for (const double v : values)
          if (v >= threshold)
            scratch.push_back(v);
        if (scratch.size() >= n - k)
          return pairOf(scratch, k - (n - scratch.size()));
      }
    }
  }
  scratch.assign(values.begin(), values.end());
  return pairOf(scratch, k);
}
}  // namespace order_statistics

}  // namespace pcl_grasp
