#include <pcl_grasp/features/impl/order_statistics.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <random>
#include <utility>
#include <vector>

using pcl_grasp::order_statistics::orderPair;
using pcl_grasp::order_statistics::orderPairNear;

namespace
{
/** The k-th and (k + 1)-th smallest by sorting (the k-th twice if it is the last). */
std::pair<double, double>
sortedPair(std::vector<double> values, std::size_t k)
{
  std::sort(values.begin(), values.end());
  return {values[k], k + 1 < values.size() ? values[k + 1] : values[k]};
}

/** n values, a third of them repeated (ties at the quantiles matter). */
std::vector<double>
randomValues(std::size_t n, std::mt19937_64& engine)
{
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> values(n);
  for (std::size_t i = 0; i < n; ++i)
    values[i] = i % 3 == 2 ? values[i / 2] : normal(engine);
  return values;
}
}  // namespace

TEST(OrderStatistics, OrderPairIsTheSortedPairAtEveryRankAndSize)
{
  std::mt19937_64 engine(3);
  std::vector<double> scratch;
  // 2048 and more take the sampled-threshold path.
  for (const std::size_t n : {1u, 2u, 5u, 100u, 2047u, 2048u, 5000u}) {
    const auto values = randomValues(n, engine);
    for (const std::size_t k : {std::size_t{0}, n / 50, n / 2, n - n / 50 - 1, n - 1}) {
      if (k >= n)
        continue;
      EXPECT_EQ(orderPair(values, k, scratch), sortedPair(values, k)) << n << " values, k " << k;
    }
  }
}

TEST(OrderStatistics, OrderPairNearEitherEndOfASmallSetIsTheSortedPair)
{
  // Ranks within 16 of either end take the one-pass path, the others a selection: every rank of
  // these sizes, on random, increasing and decreasing values (the one pass's worst orders).
  std::mt19937_64 engine(4);
  std::vector<double> scratch;
  for (const std::size_t n : {1u, 2u, 3u, 15u, 16u, 17u, 18u, 40u, 71u}) {
    auto random = randomValues(n, engine);
    auto increasing = random, decreasing = random;
    std::sort(increasing.begin(), increasing.end());
    std::sort(decreasing.rbegin(), decreasing.rend());
    for (const auto* values : {&random, &increasing, &decreasing})
      for (std::size_t k = 0; k < n; ++k)
        ASSERT_EQ(orderPair(*values, k, scratch), sortedPair(*values, k))
            << n << " values, k " << k;
  }
}

TEST(OrderStatistics, OrderPairNearIsExactWhateverTheGuess)
{
  std::mt19937_64 engine(4);
  std::vector<double> scratch;
  for (const std::size_t n : {1u, 3u, 700u, 3000u}) {
    const auto values = randomValues(n, engine);
    for (const std::size_t k : {std::size_t{0}, n / 20, n - n / 20 - 1, n - 1}) {
      if (k >= n)
        continue;
      const auto expected = sortedPair(values, k);
      const bool low_tail = k < n / 2;
      const double exact_guess = low_tail ? expected.second : expected.first;
      // Right, slightly off either way, far too tight (falls back), and a zero step.
      for (const double guess : {exact_guess, exact_guess - 0.01, exact_guess + 0.01,
                                 low_tail ? -1e6 : 1e6})
        for (const double step : {1e-3, 1e-9, 0.0}) {
          EXPECT_EQ(orderPairNear(values, k, low_tail, guess, step, scratch), expected)
              << n << " values, k " << k << ", guess " << guess << ", step " << step;
        }
    }
  }
}

TEST(OrderStatistics, SelectRankPlacesTheRankThValueAsNthElementDoes)
{
  // Random, sorted, reversed and constant values, and values with many copies, at sizes around
  // the small-set cut-off and past the buffer (std::nth_element itself).
  std::mt19937_64 engine(21);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> few(0, 3);
  for (const std::size_t size : {1u, 2u, 15u, 16u, 17u, 40u, 257u, 1024u, 1025u, 3000u}) {
    for (int kind = 0; kind < 5; ++kind) {
      std::vector<double> values(size);
      for (std::size_t i = 0; i < size; ++i) {
        const double r = unit(engine);
        values[i] = kind == 0   ? r
                    : kind == 1 ? static_cast<double>(i)
                    : kind == 2 ? -static_cast<double>(i)
                    : kind == 3 ? 0.25
                                : static_cast<double>(few(engine));
      }
      std::vector<double> sorted = values;
      std::sort(sorted.begin(), sorted.end());
      for (std::size_t rank = 0; rank < size; rank += 1 + size / 37) {
        std::vector<double> v = values;
        pcl_grasp::order_statistics::detail::selectRank(v.data(), size, rank);
        ASSERT_EQ(v[rank], sorted[rank]) << size << " values of kind " << kind << ", rank " << rank;
        ASSERT_EQ(*std::max_element(v.begin(), v.begin() + rank + 1), v[rank]);
        ASSERT_EQ(*std::min_element(v.begin() + rank, v.end()), v[rank]);
        std::sort(v.begin(), v.end());
        ASSERT_EQ(v, sorted) << "not a reordering";
      }
    }
  }
}
