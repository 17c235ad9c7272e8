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
namespace detail
{
/** The count smallest of v[0, size) (count <= size, at most kFewest) into fewest, in increasing
 * order, or the count largest in decreasing order (largest = true): one pass, inserting the few
 * values that beat the last one kept. */
constexpr std::size_t kFewest = 16;
template <bool largest>
inline void
fewestOf(const double* v, std::size_t size, std::size_t count, double* fewest)
{
  const auto before = [](double a, double b) { return largest ? a > b : a < b; };
  std::size_t kept = 0;
  for (std::size_t i = 0; i < size; ++i) {
    const double value = v[i];
    if (kept == count && !before(value, fewest[count - 1]))
      continue;
    std::size_t j = kept < count ? kept++ : count - 1;
    for (; j > 0 && before(value, fewest[j - 1]); --j)
      fewest[j] = fewest[j - 1];
    fewest[j] = value;
  }
}

/** Reorders v[0, size) so that v[rank] is the rank-th smallest, none before it larger and none
 * after it smaller, as std::nth_element does. Up to kSelectBuffer values, a quickselect whose
 * partition writes every value to both sides and counts it on one (no branch on the comparison):
 * on the few hundred values of a tail, the mispredicted branches of std::nth_element's partition
 * cost more than the selection (three times what this one takes on the tails of the axis search;
 * the tails' values come in the points' order, far from random). More values, or more rounds
 * than a fair selection takes, go to std::nth_element. */
constexpr std::size_t kSelectBuffer = 1024;
inline void
selectRank(double* v, std::size_t size, std::size_t rank)
{
  constexpr std::size_t kSmall = 16;
  if (size > kSelectBuffer) {
    std::nth_element(v, v + rank, v + size);
    return;
  }
  double high[kSelectBuffer];
  for (int rounds = 0; size > kSmall; ++rounds) {
    if (rounds == 32) {
      std::nth_element(v, v + rank, v + size);
      return;
    }
    // Of seven values spread over the set, sorted, the one at about the rank's fraction: the
    // part that holds the rank is then the smaller one, most of the time.
    double sample[7];
    for (std::size_t q = 0; q < 7; ++q)
      sample[q] = v[(size - 1) * q / 6];
    std::sort(sample, sample + 7);
    const double pivot = sample[std::min<std::size_t>(6, (rank * 6 + size / 2) / size)];
    // The values below the pivot to the front of v (in place: it never overtakes the reading),
    // the others to high.
    std::size_t below = 0, above = 0;
    for (std::size_t i = 0; i < size; ++i) {
      const double x = v[i];
      const bool is_below = x < pivot;
      v[below] = x;
      high[above] = x;
      below += static_cast<std::size_t>(is_below);
      above += static_cast<std::size_t>(!is_below);
    }
    std::copy(high, high + above, v + below);
    if (rank < below) {
      size = below;
      continue;
    }
    // With the pivot the least value nothing was dropped: its copies are dropped next.
    std::size_t dropped = below;
    if (below == 0) {
      for (std::size_t i = 0; i < size; ++i) {
        const double x = v[i];
        v[i] = v[dropped];
        v[dropped] = x;
        dropped += static_cast<std::size_t>(!(pivot < x));
      }
      if (rank < dropped)
        return;
    }
    v += dropped;
    size -= dropped;
    rank -= dropped;
  }
  // Insertion sort of the last few.
  for (std::size_t i = 1; i < size; ++i) {
    const double x = v[i];
    std::size_t j = i;
    for (; j > 0 && x < v[j - 1]; --j)
      v[j] = v[j - 1];
    v[j] = x;
  }
}

/** The rank-th and next smallest of v[0, size), reordering them. */
inline std::pair<double, double>
pairOf(double* v, std::size_t size, std::size_t rank)
{
  // A pair within kFewest of either end (the usual case in the tails of a pattern search) comes
  // from one pass keeping those few: several times faster than a selection at these sizes.
  double fewest[kFewest];
  if (rank + 2 <= kFewest) {
    const std::size_t count = std::min(size, rank + 2);
    fewestOf<false>(v, size, count, fewest);
    return {fewest[rank], rank + 1 < size ? fewest[rank + 1] : fewest[rank]};
  }
  if (size - rank <= kFewest) {
    const std::size_t t = size - rank;  // the rank-th smallest is the t-th largest
    fewestOf<true>(v, size, t, fewest);
    return {fewest[t - 1], t >= 2 ? fewest[t - 2] : fewest[t - 1]};
  }
  selectRank(v, size, rank);
  const double below = v[rank];
  const double above = rank + 1 < size ? *std::min_element(v + rank + 1, v + size) : below;
  return std::make_pair(below, above);
}

/** Room for n values in scratch. It only grows: shrinking and growing it again would zero the
 * values in between on every call, a cost of its own at thousands of values. */
inline double*
room(std::vector<double>& scratch, std::size_t n)
{
  if (scratch.size() < n)
    scratch.resize(n);
  return scratch.data();
}

/** The pair of orderPair(values, k) selected from only the values up to threshold (low_side) or
 * from threshold up, into scratch; false, with pair untouched, when too few values lie there to
 * hold the pair (the threshold was too tight). Every value is written and only those past the
 * threshold kept: no branch to mispredict. */
inline bool
pairPast(const std::vector<double>& values, std::size_t k, bool low_side, double threshold,
         std::vector<double>& scratch, std::pair<double, double>& pair)
{
  const std::size_t n = values.size();
  double* kept = room(scratch, n);
  std::size_t count = 0;
  if (low_side) {
    for (const double v : values) {
      kept[count] = v;
      count += v <= threshold;
    }
    if (count < std::min(n, k + 2))
      return false;
    pair = pairOf(kept, count, k);
    return true;
  }
  for (const double v : values) {
    kept[count] = v;
    count += v >= threshold;
  }
  if (count < n - k)
    return false;
  pair = pairOf(kept, count, k - (n - count));
  return true;
}
}  // namespace detail

/** The k-th and (k + 1)-th smallest of values (the k-th twice if it is the last), the values
 * std::nth_element and std::min_element give. For many values, a sorted strided sample picks a
 * threshold past which the two lie (checked by counting) and only the values past it are
 * selected, so a quantile near either end costs one pass instead of a full selection. */
inline std::pair<double, double>
orderPair(const std::vector<double>& values, std::size_t k, std::vector<double>& scratch)
{
  const std::size_t n = values.size();
  using detail::pairOf;
  constexpr std::size_t kSample = 256;
  if (n >= 8 * kSample) {
    std::array<double, kSample> sample;
    const std::size_t stride = n / kSample;
    for (std::size_t i = 0; i < kSample; ++i)
      sample[i] = values[i * stride];
    const bool low_side = k < n / 2;
    // Fraction of the values the tail must hold, and a sample rank past it by several standard
    // deviations of a sample quantile.
    const double needed = low_side ? static_cast<double>(k + 2) / static_cast<double>(n)
                                   : static_cast<double>(n - k) / static_cast<double>(n);
    const auto j = static_cast<std::size_t>(std::ceil(needed * kSample) + 4.0 +
                                            3.0 * std::sqrt(needed * kSample));
    if (j < kSample) {
      // Only one order statistic of the sample is needed, not the sample sorted.
      const std::size_t rank = low_side ? j : kSample - 1 - j;
      detail::selectRank(sample.data(), kSample, rank);
      std::pair<double, double> pair;
      if (detail::pairPast(values, k, low_side, sample[rank], scratch, pair))
        return pair;
    }
  }
  double* copy = detail::room(scratch, n);
  std::copy(values.begin(), values.end(), copy);
  return pairOf(copy, n, k);
}

/** orderPair(values, k) near a guess of the pair (the pair of a slightly different set, say):
 * values beyond the guess by more than step are left out if enough are left (counted, so that
 * the answer is exact whatever the guess), else step grows eightfold, at most three times, before
 * falling back on orderPair. low_tail: k is near the low end (guess = the last (k + 1)-th
 * smallest), else near the high end (guess = the last k-th smallest). */
inline std::pair<double, double>
orderPairNear(const std::vector<double>& values, std::size_t k, bool low_tail, double guess,
              double step, std::vector<double>& scratch)
{
  const std::size_t n = values.size();
  if (k >= n || !(step > 0.0))
    return orderPair(values, k, scratch);
  for (int attempt = 0; attempt < 3; ++attempt, step *= 8.0) {
    std::pair<double, double> pair;
    if (detail::pairPast(values, k, low_tail, low_tail ? guess + step : guess - step, scratch,
                         pair))
      return pair;
  }
  return orderPair(values, k, scratch);
}
}  // namespace order_statistics

}  // namespace pcl_grasp
