#include "engine/counting_sort.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

namespace talus {
namespace {

// the sort against a stable sort of the indices by key, keys past the last bucket left out,
// for team sizes that split the indices unevenly and for more threads than indices.
TEST(CountingSort, IsTheStableSortForAnyTeam) {
  constexpr std::uint32_t buckets = 37;
  std::mt19937 random(7);
  std::uniform_int_distribution<std::uint32_t> key(0, buckets + 4);  // some left out
  for (const size_t m : {size_t{0}, size_t{1}, size_t{3}, size_t{1000}}) {
    std::vector<std::uint32_t> keys(m);
    for (auto& k : keys) k = key(random);
    std::vector<std::uint32_t> expected;
    for (std::uint32_t i = 0; i < m; ++i)
      if (keys[i] < buckets) expected.push_back(i);
    std::stable_sort(expected.begin(), expected.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return keys[a] < keys[b]; });
    std::vector<std::uint32_t> expected_begin(buckets + 1, 0);
    for (const std::uint32_t i : expected) ++expected_begin[keys[i] + 1];
    std::partial_sum(expected_begin.begin(), expected_begin.end(), expected_begin.begin());
    const int before = omp_get_max_threads();
    for (const int team : {1, 2, 3, 7}) {
      omp_set_num_threads(team);
      std::vector<std::uint32_t> begin{99}, order{5, 5};  // stale contents are replaced
      stable_counting_sort(keys, buckets, begin, order);
      EXPECT_EQ(order, expected) << "m " << m << ", team " << team;
      EXPECT_EQ(begin, expected_begin) << "m " << m << ", team " << team;
    }
    omp_set_num_threads(before);
  }
}

}  // namespace
}  // namespace talus
