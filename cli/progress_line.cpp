#include "progress_line.h"

#include <cstdio>

namespace prism::cli {

ProgressLine::ProgressLine(bool enabled, std::string unit) : enabled_(enabled), unit_(std::move(unit)) {}

void ProgressLine::update(size_t done, size_t total) {
  if (!enabled_ || total == 0) return;
  const Clock::time_point now = Clock::now();
  if (firstDone_ == 0 && done > 0) {
    firstDone_ = done;
    firstAt_ = now;
  }
  std::string line = unit_ + " " + std::to_string(done) + "/" + std::to_string(total);
  if (done > firstDone_ && done < total) {
    const double each = std::chrono::duration<double>(now - firstAt_).count() / double(done - firstDone_);
    line += ", ETA " + std::to_string(static_cast<long>(each * double(total - done) + 0.5)) + "s";
  }
  std::fprintf(stderr, "\r%s\033[K", line.c_str());
  std::fflush(stderr);
  shown_ = true;
}

void ProgressLine::erase() {
  if (!shown_) return;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  shown_ = false;
}

}  // namespace prism::cli
