#pragma once
// Where a build's time went, thread by thread: `prism compile --trace FILE`
// writes it in the Chrome trace event format, which chrome://tracing and
// Perfetto (ui.perfetto.dev) draw as one lane per thread. The pipeline
// records a span for each step of each shader and each program's compile
// and its parts; bench/compile/trace_summary.py sums them up.

#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

#include <nlohmann/json.hpp>

namespace prism {

class BuildTrace {
 public:
  using Clock = std::chrono::steady_clock;

  BuildTrace();

  // One finished span on the calling thread; `detail` (a shader's path) goes into its args.
  void record(const char* name, const std::string& detail, Clock::time_point start, Clock::time_point end);

  // {"traceEvents": [...]}: one complete ("X") event per span in microseconds
  // since the trace began, and a name for every thread's lane.
  nlohmann::ordered_json chromeTrace() const;

 private:
  struct Span {
    const char* name;
    std::string detail;
    int64_t startMicros, durationMicros;
    int thread;
  };
  Clock::time_point origin_;
  mutable std::mutex mutex_;
  std::vector<Span> spans_;
  std::unordered_map<std::thread::id, int> threadIndex_;
};

// Records [construction, destruction) into `trace`; does nothing when it is null.
class TraceSpan {
 public:
  TraceSpan(BuildTrace* trace, const char* name, const std::string& detail = {})
      : trace_(trace), name_(name) {
    if (!trace_) return;
    detail_ = detail;
    start_ = BuildTrace::Clock::now();
  }
  ~TraceSpan() {
    if (trace_) trace_->record(name_, detail_, start_, BuildTrace::Clock::now());
  }
  TraceSpan(const TraceSpan&) = delete;
  TraceSpan& operator=(const TraceSpan&) = delete;

 private:
  BuildTrace* trace_;
  const char* name_;
  std::string detail_;
  BuildTrace::Clock::time_point start_;
};

}  // namespace prism
