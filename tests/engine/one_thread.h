#pragma once
// the physics checks run small worlds on one thread: a team's barriers cost more than their
// work, and many times more on a busy machine. thread counts have tests of their own.
#include <omp.h>

namespace talus::testing {

class OneThread {
 public:
  OneThread() : was_(omp_get_max_threads()) { omp_set_num_threads(1); }
  ~OneThread() { omp_set_num_threads(was_); }
  OneThread(const OneThread&) = delete;
  OneThread& operator=(const OneThread&) = delete;

 private:
  int was_;
};

}  // namespace talus::testing
