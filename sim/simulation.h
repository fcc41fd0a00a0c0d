#pragma once
// One trial's physics: a plant, an actuation scheme, the subject's input path, the visual
// delay, and optionally the model subject, stepped at a fixed dt.
//
// Time is the step index times dt; nothing here reads a clock. Each call to a step function
// advances from t_k = k dt to t_{k+1} with the manipulated variable held over the step (RK4),
// and returns the record of step k: the input and mv applied over [t_k, t_{k+1}), the plant
// state at t_k, and the displayed state (the plant state at t_k - visual_delay).
//
// Kinematic schemes (sim/actuation.h): under acceleration the driven coordinate's second
// derivative is the mv. Under angle and velocity, by default, the driven coordinate follows
// the mv through the hand's servo (sim/servo.h): its acceleration is a function of the state
// and the mv, integrated by the same RK4 step, and nothing jumps. With the ideal servo (the
// papers' schemes): under velocity the driven coordinate's first derivative is set to the mv
// at the start of each step; under angle (position) it moves at constant rate to the mv over
// the step (one physics step of lag). A jump of the driven velocity acts on the other
// coordinates as an impulse: M_ff dqdot_f = -M_fc dqdot_c (the constraint force is impulsive
// only along the driven coordinate), which keeps, e.g., the pendulum's absolute angular
// velocity when the see-saw's rotation rate jumps.

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "sim/actuation.h"
#include "sim/delay_line.h"
#include "sim/input_path.h"
#include "sim/lag_chain.h"
#include "sim/plant.h"
#include "sim/rng.h"
#include "sim/subject_model.h"

namespace balance::sim {

struct SimulationSpec {
  Actuation actuation = Actuation::Effort;
  double dt = 1e-3;           // s, physics step (1 kHz)
  double visual_delay = 0.0;  // s, between the plant and what is displayed
  Interpolation visual_interpolation = Interpolation::Linear;
  InputMapping mapping;                   // device input -> commanded mv
  ActuatorSpec actuator;                  // quantization, saturation, sampling, motor delay
  std::optional<SubjectModelSpec> model;  // the model subject, if it plays
  State initial;                          // state at t = 0 (and before); empty = all zero
};

struct StepRecord {
  std::int64_t step = 0;
  double t = 0.0;       // s, t_k
  double input = 0.0;   // normalized input u (device), or mv_cmd / gain for the model subject
  double mv_cmd = 0.0;  // commanded manipulated variable (mv units)
  double mv = 0.0;      // applied manipulated variable over [t_k, t_{k+1})
  State state;          // plant state at t_k
  State displayed;      // plant state at t_k - visual_delay (what the subject sees)
};

class Simulation {
 public:
  // Throws SpecError for a spec this plant cannot run.
  Simulation(std::shared_ptr<const Plant> plant, const SimulationSpec& spec);

  // One step driven by a device input u in [-1, 1] (no model subject).
  const StepRecord& step(double u);
  // One step driven by the model subject.
  const StepRecord& stepModel();
  // One step with a given commanded mv (replaying a logged trial); `input` is recorded.
  const StepRecord& stepCommanded(double mv_cmd, double input);

  std::int64_t stepIndex() const { return k_; }
  double time() const { return static_cast<double>(k_) * spec_.dt; }
  double dt() const { return spec_.dt; }
  const State& state() const { return x_; }
  const Plant& plant() const { return *plant_; }
  std::shared_ptr<const Plant> plantPtr() const { return plant_; }
  const SimulationSpec& spec() const { return spec_; }
  bool hasModel() const { return spec_.model.has_value(); }

  // What a frame presented at sim time `t_present` shows, and the sim time of that state:
  // the plant state at t_present - visual_delay, read from the history with the spec's
  // interpolation (exact to the interpolation, not to the frame). The one place a frame's
  // delay is computed: callers (the window's loop, the off-screen frames) give the
  // presentation time and never handle tau.
  // Clamped so no state from the future is shown: a presentation later than time() +
  // visual_delay (the delay shorter than the frame's lead, or the trial over: physics
  // stopped) shows the newest state, time(). Before t = 0 the history is the initial state.
  struct Shown {
    State state;
    double t = 0.0;  // s, sim time of `state` (t_present - visual_delay, or time())
    // s, the sim time wanted, t_present - visual_delay: above t only when clamped (what a
    // late or too-early frame falls short by, for the loop's timing log).
    double t_wanted = 0.0;
  };
  Shown shownAt(double t_present) const;

  // The failure reason once the plant has failed (sticky), nullptr before.
  const char* failure() const { return failure_; }
  // Time (s) of the first state that failed, or NaN.
  double failureTime() const { return failure_time_; }

 private:
  const StepRecord& advance(double input, double mv_cmd);
  double modelCommand();
  void integrate(double mv);
  void derivative(const State& y, double mv, double driven_accel, State& dy) const;

  std::shared_ptr<const Plant> plant_;
  SimulationSpec spec_;
  int n_;       // dof
  int order_;   // kinematic order, -1 for effort
  int driven_;  // driven coordinate, -1 for effort
  bool servo_;  // the driven coordinate follows the mv through the servo (sim/servo.h)
  DofVec b_;    // effort direction
  ActuatorPath actuator_;
  DelayLine history_;
  double visual_steps_;    // visual delay in steps
  double reaction_steps_;  // model reaction delay in steps (discrete kernel)
  int noise_steps_ = 1;
  Rng rng_;
  double noise_ = 0.0;
  double noise_next_ = 0.0;  // the next draw, when the white noise is interpolated linearly

  // Gamma kernel of the model subject: a lag chain fed by the displayed state.
  std::optional<LagChain> chain_;
  // Coloured noise and output lag of the model subject (sim/subject_model.h), if any.
  std::optional<MotorPath> motor_;

  std::int64_t k_ = 0;
  State x_;
  StepRecord rec_;
  const char* failure_ = nullptr;
  double failure_time_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace balance::sim
