#pragma once
// The one trial runner: a Simulation stepped from where it is to the trial's end (the plant
// failed, or the end step was reached), every step handed to a sink. `simulate`, `render`,
// the protocols' Session and the determinism tests run trials through it; `replay` uses its
// drives to follow a log.
//
// How to drive it:
//   batch (as fast as possible):
//     TrialRun run(sim, durationSteps(duration, sim.dt()));
//     run.runToEnd(sink);                       // model subject
//     run.runToEnd(sink, [&](const Simulation& s) { return StepInput{script.at(s.time())}; });
//   step by step (a real-time loop, a session): the caller owns time and decides when
//     while (!run.finished() && <physics behind the clock>) sink.onStep(sim, run.stepOnce({u}));
//
// Time is the simulation's step index times dt; nothing here reads a clock or does I/O.

#include <cstdint>
#include <functional>

#include "sim/simulation.h"

namespace balance::sim {

// How each step's manipulated variable is made.
enum class Drive {
  Model,    // the model subject (Simulation::stepModel)
  Input,    // a normalized device input u (Simulation::step)
  Command,  // a commanded mv with its input recorded, replaying a log (stepCommanded)
};

// The drive a simulation plays by itself: the model subject if it has one, else an input.
Drive naturalDrive(const Simulation& s);

// One step's input: u for Input; mv_cmd and u (recorded) for Command; nothing for Model.
struct StepInput {
  double u = 0.0;
  double mv_cmd = 0.0;
};

// Receives every step of a run: the step's record and the simulation after it.
class StepSink {
 public:
  virtual ~StepSink() = default;
  virtual void onStep(const Simulation& s, const StepRecord& rec) = 0;
};

// The input of the step about to be taken (at s.stepIndex()), for the Input and Command drives.
using InputSource = std::function<StepInput(const Simulation& s)>;

// Steps in a trial of `duration` s at step dt: round(duration / dt), the protocols' count.
std::int64_t durationSteps(double duration, double dt);
// The first step count k at which the simulation's time k dt reaches t (within 1e-12 s).
std::int64_t stepsToReach(double t, double dt);

class TrialRun {
 public:
  // Runs `s` (not owned, outlives the run) until its step index is `end_step` or the plant
  // has failed.
  TrialRun(Simulation& s, std::int64_t end_step, Drive drive);
  TrialRun(Simulation& s, std::int64_t end_step) : TrialRun(s, end_step, naturalDrive(s)) {}

  // Over: the plant failed (possibly in its initial state) or the end step was reached.
  bool finished() const { return fell() || reachedEnd(); }
  bool fell() const { return s_.failure() != nullptr; }
  bool reachedEnd() const { return s_.stepIndex() >= end_step_; }

  // One step with the run's drive (or another). Stepping a finished run is allowed (a replay
  // follows its log, which may go on after a fall); the caller's loop decides.
  const StepRecord& stepOnce(const StepInput& in = {}) { return stepOnce(drive_, in); }
  const StepRecord& stepOnce(Drive d, const StepInput& in = {});

  // Steps until finished(), each step to `sink`. The Input and Command drives need `input`.
  void runToEnd(StepSink& sink, const InputSource& input = {});

  const Simulation& simulation() const { return s_; }
  Drive drive() const { return drive_; }
  std::int64_t endStep() const { return end_step_; }

 private:
  Simulation& s_;
  std::int64_t end_step_;
  Drive drive_;
};

}  // namespace balance::sim
