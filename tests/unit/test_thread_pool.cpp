// The thread pool behind the PF planner's waves of calls: every index once, on at most `threads` workers,
// and an exception of one iteration rethrown in the caller after the others ran.
#include <gtest/gtest.h>

#include <atomic>
#include <set>
#include <stdexcept>
#include <vector>

#include "common/thread_pool.hpp"

namespace pfdrive {
namespace {

TEST(ThreadPool, RunsEveryIndexExactlyOnceOnItsWorkers) {
  for (int threads : {1, 2, 4}) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.threads(), threads);
    for (int round = 0; round < 50; ++round) {  // the same pool, many loops
      const int n = 1 + round % 13;
      std::vector<std::atomic<int>> hits(static_cast<std::size_t>(n));
      std::vector<int> worker_of(static_cast<std::size_t>(n), -1);
      pool.parallelFor(n, [&](int i, int worker) {
        hits[static_cast<std::size_t>(i)].fetch_add(1);
        worker_of[static_cast<std::size_t>(i)] = worker;
      });
      for (int i = 0; i < n; ++i) {
        EXPECT_EQ(hits[static_cast<std::size_t>(i)].load(), 1) << threads << " " << round << " " << i;
        EXPECT_GE(worker_of[static_cast<std::size_t>(i)], 0);
        EXPECT_LT(worker_of[static_cast<std::size_t>(i)], threads);
      }
    }
  }
}

TEST(ThreadPool, AnExceptionReachesTheCallerAfterTheOtherIterations) {
  ThreadPool pool(3);
  std::atomic<int> ran{0};
  EXPECT_THROW(pool.parallelFor(20,
                                [&](int i, int) {
                                  ran.fetch_add(1);
                                  if (i == 7) throw std::runtime_error("iteration 7");
                                }),
               std::runtime_error);
  EXPECT_EQ(ran.load(), 20);
  // Still usable.
  std::atomic<int> again{0};
  pool.parallelFor(5, [&](int, int) { again.fetch_add(1); });
  EXPECT_EQ(again.load(), 5);
}

}  // namespace
}  // namespace pfdrive
