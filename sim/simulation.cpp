#include "sim/simulation.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "sim/small_solve.h"
#include "sim/spec_error.h"
#include "sim/trial_budget.h"

namespace balance::sim {

namespace {

void requireFinite(double v, double lo, const char* what, const char* unit) {
  if (!std::isfinite(v) || v < lo) {
    throw SpecError(std::string(what) + " must be a finite number >= " + std::to_string(lo) + " " +
                    unit);
  }
}

}  // namespace

Simulation::Simulation(std::shared_ptr<const Plant> plant, const SimulationSpec& spec)
    : plant_(std::move(plant)),
      spec_(spec),
      n_(plant_->dof()),
      order_(kinematicOrder(spec.actuation)),
      driven_(order_ >= 0 ? plant_->drivenCoordinate() : -1),
      servo_(servoActs(spec.actuator.servo, spec.actuation)),
      b_(plant_->effortDirection()),
      actuator_(spec.actuator, spec.dt > 0 ? spec.dt : 1.0),
      history_(1, 1),
      visual_steps_(0),
      reaction_steps_(0),
      rng_(spec.model ? spec.model->seed : 0) {
  if (!std::isfinite(spec_.dt) || spec_.dt <= 0.0 || spec_.dt > 0.1) {
    throw SpecError("physics step dt must be in (0, 0.1] s");
  }
  const auto supported = supportedActuations(plant_->kind());
  if (std::find(supported.begin(), supported.end(), spec_.actuation) == supported.end()) {
    throw SpecError("this plant cannot be driven by " +
                    std::string(actuationName(plant_->kind(), spec_.actuation)));
  }
  requireFinite(spec_.visual_delay, 0.0, "visual delay", "s");
  checkServo(spec_.actuator.servo, spec_.actuation, spec_.dt);
  if (!std::isfinite(spec_.mapping.gain)) throw SpecError("input gain must be finite");
  if (!(spec_.mapping.dead_zone >= 0.0 && spec_.mapping.dead_zone < 1.0)) {
    throw SpecError("dead zone must be in [0, 1) (a fraction of the input range)");
  }
  const int width = 2 * n_;
  if (spec_.initial.size() == 0) spec_.initial = State::Zero(width);
  if (spec_.initial.size() != width) {
    throw SpecError("initial state has " + std::to_string(spec_.initial.size()) +
                    " components; this plant has " + std::to_string(width));
  }
  for (int i = 0; i < width; ++i) {
    if (!std::isfinite(spec_.initial[i])) throw SpecError("initial state is not finite");
  }
  visual_steps_ = spec_.visual_delay / spec_.dt;
  bool gamma = false;

  if (spec_.model) {
    const auto& m = *spec_.model;
    requireFinite(m.reaction_delay, 0.0, "reaction delay", "s");
    requireFinite(m.motor_noise, 0.0, "motor noise", "(mv units)");
    for (double th : m.threshold) requireFinite(th, 0.0, "perception threshold", "");
    motor_.emplace(m, spec_.dt);  // checks noise_tau and output_lag
    if (m.motor_noise > 0.0 && !(m.noise_tau > 0.0)) {
      const double steps = m.noise_period / spec_.dt;
      if (!std::isfinite(steps) || steps < 0.5 || std::abs(steps - std::round(steps)) > 1e-6) {
        throw SpecError("noise period must be a positive multiple of the physics step");
      }
      noise_steps_ = static_cast<int>(std::round(steps));
    }
    if (m.kernel.kind == DelayKernel::Kind::Gamma) {
      if (m.kernel.n < 1) throw SpecError("gamma kernel order n must be >= 1 (gamma:n)");
      if (m.reaction_delay <= 0.0) throw SpecError("a gamma kernel needs a delay > 0");
      gamma = true;
    } else {
      reaction_steps_ = m.reaction_delay / spec_.dt;
    }
  }

  // The entry points refuse such a trial first (sim/trial_budget.h); this keeps any other
  // caller from allocating gigabytes.
  const double delays =
      spec_.visual_delay + (spec_.model && !gamma ? spec_.model->reaction_delay : 0.0);
  const double history = delayHistorySteps(delays, spec_.dt);
  if (history > kMaxHistorySteps) {
    throw SpecError("the delays need a history of " + std::to_string(history) +
                    " states at this dt; the limit is " + std::to_string(kMaxHistorySteps));
  }
  history_ = DelayLine(width, static_cast<int>(history));

  if (gamma) {
    chain_.emplace(spec_.model->kernel.n, spec_.model->reaction_delay, spec_.dt, width);
    chain_->reset(spec_.initial);
  }

  x_ = spec_.initial;
  history_.reset(x_);
  history_.push(x_);
  actuator_.reset();
  failure_ = plant_->failure(x_);
  if (failure_) failure_time_ = 0.0;
}

const StepRecord& Simulation::step(double u) {
  if (spec_.model) throw SpecError("step(u) called on a simulation with a model subject");
  return advance(u, mapInput(spec_.mapping, u));
}

const StepRecord& Simulation::stepModel() {
  if (!spec_.model) throw SpecError("stepModel() called on a simulation without a model subject");
  const double mv_cmd = modelCommand();
  const double gain = spec_.mapping.gain;
  return advance(gain != 0.0 ? mv_cmd / gain : mv_cmd, mv_cmd);
}

const StepRecord& Simulation::stepCommanded(double mv_cmd, double input) {
  return advance(input, mv_cmd);
}

double Simulation::modelCommand() {
  const auto& m = *spec_.model;
  const int width = 2 * n_;
  State y(width);
  if (chain_) {
    y = chain_->output();
  } else {
    y = history_.readStepsAgo(visual_steps_ + reaction_steps_, spec_.visual_interpolation);
  }
  double mv = pdLaw(m, y, n_);
  if (m.motor_noise > 0.0) {
    if (m.noise_tau > 0.0) {
      noise_ = motor_->colouredNoise(rng_.normal());
      mv += noise_;
    } else if (m.noise_interpolation == Interpolation::Hold) {
      if (k_ % noise_steps_ == 0) noise_ = m.motor_noise * rng_.normal();
      mv += noise_;
    } else {
      // Linear between the draws at the period boundaries: noise_ is the draw at the
      // current period's start, noise_next_ the one at its end.
      const std::int64_t phase = k_ % noise_steps_;
      if (phase == 0) {
        noise_ = k_ == 0 ? m.motor_noise * rng_.normal() : noise_next_;
        noise_next_ = m.motor_noise * rng_.normal();
      }
      const double s = static_cast<double>(phase) / noise_steps_;
      mv += noise_ + s * (noise_next_ - noise_);
    }
  }
  if (m.output_lag > 0.0) mv = motor_->lag(mv);
  return mv;
}

Simulation::Shown Simulation::shownAt(double t_present) const {
  const double t_wanted = t_present - spec_.visual_delay;
  const double t_shown = std::min(t_wanted, time());  // no state from the future
  return {history_.readAt(t_shown, spec_.dt, spec_.visual_interpolation), t_shown, t_wanted};
}

const StepRecord& Simulation::advance(double input, double mv_cmd) {
  rec_.step = k_;
  rec_.t = time();
  rec_.state = x_;
  rec_.displayed = history_.readStepsAgo(visual_steps_, spec_.visual_interpolation);
  rec_.input = input;
  rec_.mv_cmd = mv_cmd;
  rec_.mv = actuator_.apply(k_, mv_cmd);

  integrate(rec_.mv);
  ++k_;
  history_.push(x_);
  if (chain_) {
    chain_->step(rec_.displayed, history_.readStepsAgo(visual_steps_, spec_.visual_interpolation));
  }
  if (failure_ == nullptr) {
    failure_ = plant_->failure(x_);
    if (failure_ != nullptr) failure_time_ = time();
  }
  return rec_;
}

namespace {

// With the driven coordinate's entry prescribed (its acceleration, or its velocity jump), the
// free coordinates' entries of y solve M_ff y_f = f_f - M_fc y_driven (f = nullptr: no force,
// the impulsive response M_ff dqdot_f = -M_fc jump). Returns y, driven entry included.
DofVec prescribedSolve(const DofMat& M, const DofVec* f, int driven, double prescribed) {
  const int n = static_cast<int>(M.rows());
  int free_idx[kMaxDof];
  int nf = 0;
  for (int i = 0; i < n; ++i) {
    if (i != driven) free_idx[nf++] = i;
  }
  DofMat Mff(nf, nf);
  DofVec rhs(nf);
  for (int a = 0; a < nf; ++a) {
    rhs[a] = f != nullptr ? (*f)[free_idx[a]] - M(free_idx[a], driven) * prescribed
                          : -M(free_idx[a], driven) * prescribed;
    for (int b = 0; b < nf; ++b) Mff(a, b) = M(free_idx[a], free_idx[b]);
  }
  const DofVec sol = solveSpd(Mff, rhs);
  DofVec y(n);
  y[driven] = prescribed;
  for (int a = 0; a < nf; ++a) y[free_idx[a]] = sol[a];
  return y;
}

}  // namespace

// Written into `dy` with plain loops rather than returned as Eigen expressions: the copies
// and resizes of the fixed-capacity vectors cost more than the arithmetic at this size (issue
// 15). The operations, and their order, are those of the expressions they replace
// (F + b mv, y.head/tail, dy = [qd; qdd]), so every result is the same to the bit.
void Simulation::derivative(const State& y, double mv, double driven_accel, State& dy) const {
  const int n = n_;
  DofVec q(n);
  DofVec qd(n);
  for (int i = 0; i < n; ++i) {
    q[i] = y[i];
    qd[i] = y[n + i];
  }
  DofMat M;
  DofVec F;
  plant_->dynamics(q, qd, M, F);
  for (int i = 0; i < n; ++i) dy[i] = qd[i];
  if (order_ < 0) {
    double rhs[kMaxDof];
    for (int i = 0; i < n; ++i) rhs[i] = F[i] + b_[i] * mv;
    solveSpdInto(M, rhs, dy.data() + n);
    return;
  }
  DofVec qdd;
  if (servo_) {
    const double c_accel =
        servoAcceleration(spec_.actuator.servo, order_, mv, y[driven_], y[n + driven_]);
    qdd = prescribedSolve(M, &F, driven_, c_accel);
  } else {
    qdd = prescribedSolve(M, &F, driven_, driven_accel);
  }
  for (int i = 0; i < n; ++i) dy[n + i] = qdd[i];
}

void Simulation::integrate(double mv) {
  const double dt = spec_.dt;
  double accel = 0.0;
  if (order_ == 2) {
    accel = mv;
  } else if (order_ >= 0 && !servo_) {
    const double v_new = order_ == 1 ? mv : (mv - x_[driven_]) / dt;
    const double jump = v_new - x_[n_ + driven_];
    if (jump != 0.0) {
      // Impulsive response of the free coordinates: M_ff dqdot_f = -M_fc jump.
      const DofVec dqd = prescribedSolve(plant_->massMatrix(x_.head(n_)), nullptr, driven_, jump);
      for (int i = 0; i < n_; ++i) {
        if (i != driven_) x_[n_ + i] += dqd[i];
      }
      x_[n_ + driven_] = v_new;
    }
  }
  // Classical RK4 with the mv held over the step, element by element in the order of the
  // Eigen expressions it replaces: x + (h k), and x + (dt / 6) (((k1 + 2 k2) + 2 k3) + k4).
  const int w = 2 * n_;
  const double h2 = 0.5 * dt;
  const double h6 = dt / 6.0;
  State k1(w), k2(w), k3(w), k4(w), y(w);
  derivative(x_, mv, accel, k1);
  for (int i = 0; i < w; ++i) y[i] = x_[i] + h2 * k1[i];
  derivative(y, mv, accel, k2);
  for (int i = 0; i < w; ++i) y[i] = x_[i] + h2 * k2[i];
  derivative(y, mv, accel, k3);
  for (int i = 0; i < w; ++i) y[i] = x_[i] + dt * k3[i];
  derivative(y, mv, accel, k4);
  for (int i = 0; i < w; ++i) x_[i] += h6 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  if (order_ == 0 && !servo_)
    x_[driven_] = mv;  // the see-saw (or base) has reached the commanded value
}

}  // namespace balance::sim
