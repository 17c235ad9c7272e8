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
