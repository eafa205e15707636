#pragma once
// a stable counting sort in parallel, for the neighbour build: the grid's members by cell, the
// incoming pairs by sphere. run serially these were the build's largest serial parts (a build
// every ~50 steps at C_dt 0.3, while the other thread waited).
#include <omp.h>

#include <cstddef>
#include <vector>

namespace talus {

// the indices i in [0, keys.size()) with keys[i] < buckets, grouped by key and ascending within a
// key; an index with keys[i] >= buckets is left out. begin gets buckets + 1 offsets into order.
// each thread counts a contiguous range of indices and then places it, the ranges in order, so
// the result is the serial sort's for any thread count. cost: a count a thread and bucket.
template <class Index>
void stable_counting_sort(const std::vector<Index>& keys, size_t buckets, std::vector<Index>& begin,
                          std::vector<Index>& order) {
  const size_t m = keys.size();
  const int team = omp_get_max_threads();
  // thread t's count in bucket c at [t * buckets + c], then where its first one goes.
  std::vector<Index> at(static_cast<size_t>(team) * buckets, 0);
  begin.resize(buckets + 1);  // every entry is set below
#pragma omp parallel num_threads(team)
  {
    const size_t t = omp_get_thread_num(), used = omp_get_num_threads();
    const size_t from = m * t / used, to = m * (t + 1) / used;
    Index* mine = at.data() + t * buckets;
    for (size_t i = from; i < to; ++i)
      if (keys[i] < buckets) ++mine[keys[i]];
#pragma omp barrier
#pragma omp single
    {
      Index next = 0;
      for (size_t c = 0; c < buckets; ++c) {
        begin[c] = next;
        for (size_t u = 0; u < used; ++u) {
          const Index count = at[u * buckets + c];
          at[u * buckets + c] = next;
          next += count;
        }
      }
      begin[buckets] = next;
      order.resize(next);
    }  // the single's implied barrier: every thread's places are set
    for (size_t i = from; i < to; ++i)
      if (keys[i] < buckets) order[mine[keys[i]]++] = static_cast<Index>(i);
  }
}

}  // namespace talus
