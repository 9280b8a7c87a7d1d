#include "prism/compiler/task_pool.h"

#include <algorithm>
#include <thread>

namespace prism {

TaskPool::TaskPool(unsigned threads) : threads_(std::max(1u, threads)) {}

void TaskPool::submit(int priority, std::function<void()> task) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back({priority, submitted_++, std::move(task)});
    std::push_heap(queue_.begin(), queue_.end());
  }
  changed_.notify_one();
}

void TaskPool::work() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    // Done only when nothing is queued and no running task can submit more.
    changed_.wait(lock, [&] { return !queue_.empty() || running_ == 0; });
    if (queue_.empty()) break;
    std::pop_heap(queue_.begin(), queue_.end());
    std::function<void()> task = std::move(queue_.back().task);
    queue_.pop_back();
    ++running_;
    lock.unlock();
    task();
    lock.lock();
    --running_;
    if (running_ == 0 && queue_.empty()) changed_.notify_all();
  }
  changed_.notify_all();
}

void TaskPool::run() {
  std::vector<std::thread> helpers;
  for (unsigned t = 1; t < threads_; ++t) helpers.emplace_back([this] { work(); });
  work();
  for (std::thread& helper : helpers) helper.join();
}

}  // namespace prism
