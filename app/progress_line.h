#pragma once
// A progress line for commands that can take a while (export, render): "balancelab export:
// 42% (420,000 of 1,000,000 samples), 3 s left". Drawn only when its stream is a terminal
// (a log file or a pipe gets nothing), only once the work has run kShowAfter (a short export
// prints nothing), redrawn at most every kRedraw, and erased when done, so the command's
// own output stays as it was.

#include <chrono>
#include <cstdint>
#include <string>

namespace balance::app {

class ProgressLine {
 public:
  static constexpr std::chrono::milliseconds kShowAfter{2000};
  static constexpr std::chrono::milliseconds kRedraw{200};

  // `what` opens the line ("balancelab export"); `unit` names what is counted ("samples").
  // fd: the stream (stderr); show_after: kShowAfter but in tests.
  ProgressLine(std::string what, std::string unit, int fd = 2,
               std::chrono::milliseconds show_after = kShowAfter);
  ~ProgressLine();  // finish()
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  // `total` 0: unknown (the count alone is shown).
  void update(std::int64_t done, std::int64_t total);
  // Erases the line if one was drawn.
  void finish();
  bool enabled() const { return enabled_; }

 private:
  using Clock = std::chrono::steady_clock;
  void write(const std::string& s) const;

  std::string what_, unit_;
  int fd_;
  bool enabled_;
  std::chrono::milliseconds show_after_;
  Clock::time_point start_, last_;
  bool drawn_ = false;
  std::size_t width_ = 0;
};

// "1,234,567".
std::string groupedCount(std::int64_t n);

}  // namespace balance::app
