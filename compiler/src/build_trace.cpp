#include "prism/compiler/build_trace.h"

#include <algorithm>

namespace prism {

BuildTrace::BuildTrace() : origin_(Clock::now()) {}

void BuildTrace::record(const char* name, const std::string& detail, Clock::time_point start, Clock::time_point end) {
  auto micros = [&](Clock::time_point t) {
    return std::chrono::duration_cast<std::chrono::microseconds>(t - origin_).count();
  };
  std::lock_guard<std::mutex> lock(mutex_);
  const auto [it, added] =
      threadIndex_.emplace(std::this_thread::get_id(), static_cast<int>(threadIndex_.size()));
  spans_.push_back({name, detail, micros(start), micros(end) - micros(start), it->second});
}

nlohmann::ordered_json BuildTrace::chromeTrace() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<Span> spans = spans_;
  // By start, and an enclosing span before the spans it holds.
  std::stable_sort(spans.begin(), spans.end(), [](const Span& a, const Span& b) {
    if (a.startMicros != b.startMicros) return a.startMicros < b.startMicros;
    return a.durationMicros > b.durationMicros;
  });
  nlohmann::ordered_json events = nlohmann::ordered_json::array();
  for (size_t t = 0; t < threadIndex_.size(); ++t)
    events.push_back({{"name", "thread_name"},
                      {"ph", "M"},
                      {"pid", 1},
                      {"tid", t},
                      {"args", {{"name", t == 0 ? "first thread" : "thread " + std::to_string(t)}}}});
  for (const Span& span : spans) {
    nlohmann::ordered_json event{{"name", span.name},  {"ph", "X"},  {"ts", span.startMicros},
                                 {"dur", span.durationMicros}, {"pid", 1}, {"tid", span.thread}};
    if (!span.detail.empty()) event["args"] = {{"shader", span.detail}};
    events.push_back(std::move(event));
  }
  return {{"traceEvents", std::move(events)}, {"displayTimeUnit", "ms"}};
}

}  // namespace prism
