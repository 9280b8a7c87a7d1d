// The build's task pool: priorities, order, and tasks that submit tasks.

#include <gtest/gtest.h>

#include <atomic>
#include <string>

#include "prism/compiler/task_pool.h"

namespace prism {
namespace {

TEST(TaskPool, OneThreadRunsTheHighestPriorityFirstThenInOrderOfSubmission) {
  TaskPool pool(1);
  std::string order;
  pool.submit(0, [&] { order += 'a'; });
  pool.submit(1, [&] {
    order += 'b';
    // Submitted while running: it outranks what waits.
    pool.submit(2, [&] { order += 'c'; });
  });
  pool.submit(0, [&] { order += 'd'; });
  pool.submit(1, [&] { order += 'e'; });
  pool.run();
  EXPECT_EQ(order, "bcead");
}

TEST(TaskPool, EveryTaskRunsIncludingThoseSubmittedByTasksOnAnyThread) {
  for (unsigned threads : {1u, 2u, 8u}) {
    TaskPool pool(threads);
    std::atomic<int> ran{0};
    for (int i = 0; i < 200; ++i)
      pool.submit(i % 3, [&] {
        ++ran;
        // A chain: the pool must not end while a running task can still submit.
        pool.submit(5, [&] {
          ++ran;
          pool.submit(0, [&] { ++ran; });
        });
      });
    pool.run();
    EXPECT_EQ(ran, 600) << threads << " threads";
  }
}

}  // namespace
}  // namespace prism
