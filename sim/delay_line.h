#pragma once
// A timestamped history of states, read at t - tau with an explicit interpolation.
//
// Samples are pushed once per physics step; sample k belongs to time k dt (the history never
// reads a clock). Before the first sample, and before t = 0, the history equals the initial
// state (the papers' initial function is constant). A delay that is a whole number of steps
// reads a stored sample exactly; other delays interpolate between the two samples around
// t - tau (Linear) or take the latest sample not later than t - tau (Hold).

#include <cstdint>
#include <vector>

#include "sim/types.h"

namespace balance::sim {

enum class Interpolation { Linear, Hold };

class DelayLine {
 public:
  // width: state size; capacity: samples kept (at least the longest delay in steps + 2).
  DelayLine(int width, int capacity);

  // Forget everything; the history before the first push equals `initial`.
  void reset(const State& initial);
  // Append the sample of the next step.
  void push(const State& s);

  // The state `steps` steps before the newest sample (steps >= 0, fractional allowed).
  State readStepsAgo(double steps, Interpolation interp) const;
  // The state at time t (s), given the newest sample's step index and dt. Times after the
  // newest sample return the newest sample (the history holds no future).
  State readAt(double t, double dt, Interpolation interp) const;

  std::int64_t newestStep() const { return newest_; }  // -1 before the first push
  int capacity() const { return capacity_; }

 private:
  // Sample `m` steps before the newest one, clamped to what is stored (or the initial state).
  const double* sample(std::int64_t m) const;

  int width_;
  int capacity_;
  std::vector<double> ring_;  // capacity x width
  std::vector<double> initial_;
  std::int64_t newest_ = -1;  // step index of the newest sample
};

}  // namespace balance::sim
