#include "sim/trial_runner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace balance::sim {

namespace {
constexpr double kTimeSlack = 1e-12;  // s: a time within this of a step's time is at that step
}

Drive naturalDrive(const Simulation& s) {
  return s.hasModel() ? Drive::Model : Drive::Input;
}

std::int64_t durationSteps(double duration, double dt) {
  return static_cast<std::int64_t>(std::llround(duration / dt));
}

std::int64_t stepsToReach(double t, double dt) {
  // The same test a loop "while k dt < t - slack" makes, without running it: start from the
  // quotient and correct for its rounding.
  const double q = std::floor((t - kTimeSlack) / dt);
  if (!(q < 9e18)) return std::numeric_limits<std::int64_t>::max();  // never, in practice
  auto k = static_cast<std::int64_t>(std::max(0.0, q));
  while (k > 0 && !(static_cast<double>(k - 1) * dt < t - kTimeSlack)) --k;
  while (static_cast<double>(k) * dt < t - kTimeSlack) ++k;
  return k;
}

TrialRun::TrialRun(Simulation& s, std::int64_t end_step, Drive drive)
    : s_(s), end_step_(end_step), drive_(drive) {}

const StepRecord& TrialRun::stepOnce(Drive d, const StepInput& in) {
  switch (d) {
    case Drive::Model:
      return s_.stepModel();
    case Drive::Input:
      return s_.step(in.u);
    case Drive::Command:
      return s_.stepCommanded(in.mv_cmd, in.u);
  }
  throw std::logic_error("TrialRun: unknown drive");
}

void TrialRun::runToEnd(StepSink& sink, const InputSource& input) {
  if (drive_ != Drive::Model && !input) {
    throw std::logic_error("TrialRun::runToEnd: the input and command drives need an input");
  }
  while (!finished()) {
    const StepRecord& rec = drive_ == Drive::Model ? stepOnce() : stepOnce(input(s_));
    sink.onStep(s_, rec);
  }
}

}  // namespace balance::sim
