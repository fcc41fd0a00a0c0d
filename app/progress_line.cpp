#include "app/progress_line.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace balance::app {

std::string groupedCount(std::int64_t n) {
  std::string digits = std::to_string(n < 0 ? -n : n);
  std::string out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return n < 0 ? "-" + out : out;
}

ProgressLine::ProgressLine(std::string what, std::string unit, int fd,
                           std::chrono::milliseconds show_after)
    : what_(std::move(what)),
      unit_(std::move(unit)),
      fd_(fd),
      enabled_(::isatty(fd) == 1),
      show_after_(show_after),
      start_(Clock::now()),
      last_(start_) {}

ProgressLine::~ProgressLine() {
  finish();
}

void ProgressLine::write(const std::string& s) const {
  std::size_t off = 0;
  while (off < s.size()) {
    const ssize_t n = ::write(fd_, s.data() + off, s.size() - off);
    if (n <= 0) return;  // a terminal that went away: progress is not worth an error
    off += static_cast<std::size_t>(n);
  }
}

void ProgressLine::update(std::int64_t done, std::int64_t total) {
  if (!enabled_) return;
  const Clock::time_point now = Clock::now();
  if (now - start_ < show_after_ || (drawn_ && now - last_ < kRedraw)) return;
  last_ = now;
  std::string line = what_ + ": ";
  if (total > 0) {
    const double f = std::clamp(static_cast<double>(done) / static_cast<double>(total), 0.0, 1.0);
    line += std::to_string(static_cast<int>(std::floor(100 * f))) + "% (" + groupedCount(done) +
            " of " + groupedCount(total) + " " + unit_ + ")";
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    if (f > 0.01 && f < 1.0) {
      line +=
          ", " + std::to_string(static_cast<long>(std::ceil(elapsed * (1 - f) / f))) + " s left";
    }
  } else {
    line += groupedCount(done) + " " + unit_;
  }
  const std::size_t w = line.size();
  if (w < width_) line += std::string(width_ - w, ' ');
  width_ = std::max(width_, w);
  write("\r" + line);
  drawn_ = true;
}

void ProgressLine::finish() {
  if (!drawn_) return;
  write("\r" + std::string(width_, ' ') + "\r");
  drawn_ = false;
}

}  // namespace balance::app
