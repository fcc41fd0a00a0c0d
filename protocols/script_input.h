#pragma once
// Scripted subject input (`balancelab run --input script:FILE`): a CSV of timestamped
// normalized inputs, replayed in every trial.
//
// Format (example: data/scripts/step-and-hold.csv):
//   # comment lines start with '#'; blank lines are ignored
//   t,u
//   0.0,0.0
//   0.5,0.25
//   ...
// t: seconds from the start of the trial's running phase (sim time), >= 0, strictly
//    increasing. u: normalized input in [-1, 1] (the device range; the protocol's input.gain
//    and dead zone map it to the manipulated variable).
// Interpolation = hold: at physics step k (t_k = k dt) the input is the latest sample with
// t_i <= t_k (to 1e-9 s, so a sample at 0.1 s counts at step 100 of 1 ms); 0 before the first
// sample; the last value is held after the last sample.
// In a reaction-time block the script's response is the first sample with |u| >= 0.5
// (firstResponse), at its t from the start of the trial's running phase.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace balance::protocols {

// The largest script read (a 1 kHz input for ~50 min of trial at ~20 bytes a line).
inline constexpr std::size_t kMaxScriptBytes = std::size_t{64} << 20;

class InputScript {
 public:
  // Throws InputError (protocols/diagnostics.h) listing every bad line. A UTF-8 byte-order
  // mark at the start is skipped.
  static InputScript parse(std::string_view text, const std::string& path);
  // Also refuses a folder, a device or pipe, and a file over kMaxScriptBytes.
  static InputScript load(const std::string& path);

  double at(double t) const;
  // A reaction trial's response (protocols/reaction.h): the first sample with |u| >= 0.5, as
  // (t, sign of u); nullopt if there is none. Every reaction trial gets the same response
  // time (trial time: s from the start of its running phase, the foreperiod's start).
  struct Response {
    double t = 0.0;
    int direction = 0;  // -1 or +1
  };
  std::optional<Response> firstResponse() const;
  std::size_t size() const { return t_.size(); }
  double lastTime() const { return t_.empty() ? 0.0 : t_.back(); }

 private:
  std::vector<double> t_;  // s
  std::vector<double> u_;  // 1
};

}  // namespace balance::protocols
