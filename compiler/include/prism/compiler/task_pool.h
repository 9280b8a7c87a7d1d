#pragma once
// A fixed set of threads running tasks that may submit further tasks, for a
// build whose steps feed each other (one shader's programs compile while the
// next shader is still being preprocessed). Tasks of a higher priority run
// first, tasks of one priority in the order they were submitted; with one
// thread that order is exact, so a one-thread build runs the same way every
// time. Tasks must not throw.

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <vector>

namespace prism {

class TaskPool {
 public:
  explicit TaskPool(unsigned threads);

  // From any thread, before or during run().
  void submit(int priority, std::function<void()> task);

  // Runs tasks on `threads` threads (the caller's among them) until none is
  // queued or running.
  void run();

 private:
  struct Queued {
    int priority;
    uint64_t order;
    std::function<void()> task;
    bool operator<(const Queued& other) const {
      // A max-heap: the highest priority, then the earliest, on top.
      return priority != other.priority ? priority < other.priority : order > other.order;
    }
  };
  void work();

  unsigned threads_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<Queued> queue_;  // a heap
  uint64_t submitted_ = 0;
  unsigned running_ = 0;
};

}  // namespace prism
