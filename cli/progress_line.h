#pragma once
// A progress line on a terminal, rewritten in place: "cases 12/512, ETA 40s".
// Nothing is written when disabled (stderr not a terminal, --json). erase()
// clears it before other output, so the scrollback keeps only results. The
// ETA is left out until two items are done: the first includes starting the
// device and would inflate it.

#include <chrono>
#include <cstddef>
#include <string>

namespace prism::cli {

class ProgressLine {
 public:
  ProgressLine(bool enabled, std::string unit);
  void update(size_t done, size_t total);
  void erase();

 private:
  using Clock = std::chrono::steady_clock;
  bool enabled_;
  std::string unit_;
  bool shown_ = false;
  size_t firstDone_ = 0;  // items done when the rate's clock started
  Clock::time_point firstAt_;
};

}  // namespace prism::cli
