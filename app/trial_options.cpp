#include "app/trial_options.h"

#include <CLI/CLI.hpp>

#include "app/cli_util.h"
#include "sim/enum_names.h"
#include "sim/gains.h"
#include "sim/model_code.h"
#include "sim/spec_error.h"
#include "sim/trial_budget.h"

namespace balance::app {

void addPlantOptions(CLI::App& cmd, TrialOptions& o) {
  cmd.add_option("--model", o.model,
                 "paper 000 model code P.S.C (e.g. 1.4.2: ball-beam, torque, delayed)");
  cmd.add_option("--plant", o.plant,
                 "plant by name (ball-beam, pendulum-cart-beam, stick-cart, reaction-wheel)");
  cmd.add_option("--actuation", o.actuation,
                 "actuation scheme: angle|velocity|acceleration|torque (see-saws), "
                 "position|velocity|acceleration|force (stick), torque (reaction wheel)");
}

void addServoOptions(CLI::App& cmd, TrialOptions& o) {
  cmd.add_option("--servo", o.servo,
                 "how the see-saw (stick's base) follows the mv under angle/position and velocity "
                 "control: hand (a servo of natural frequency --servo-wn: the motion does not "
                 "depend on the device's report rate) or ideal (the papers' schemes)")
      ->capture_default_str();
  cmd.add_option("--servo-wn", o.servo_wn,
                 "natural frequency of the hand servo (rad/s): angle control c'' = wn^2 (mv - c) "
                 "- 2 wn c' (lag 2/wn), velocity control c'' = wn (mv - c') (lag 1/wn)")
      ->capture_default_str();
}

void addTrialOptions(CLI::App& cmd, TrialOptions& o) {
  addPlantOptions(cmd, o);
  addServoOptions(cmd, o);
  cmd.add_option("--delay", o.delay,
                 "feedback delay tau of the model subject (s). With --kernel gamma:N it is the "
                 "position of the weight's maximum (paper 001 eq. 2.3), not its mean "
                 "(the mean is (N+1) tau / N)")
      ->capture_default_str();
  cmd.add_option("--visual-delay", o.visual_delay,
                 "delay between the plant and the display (s), added to --delay")
      ->capture_default_str();
  cmd.add_option("--kernel", o.kernel,
                 "delay kernel: discrete, or gamma:N (paper 001 eq. 2.3, N >= 1)")
      ->capture_default_str();
  cmd.add_option("--gains", o.gains,
                 "PD gains by the papers' names, e.g. Px=-20,Dx=-5 (units in --help)");
  cmd.add_option("--param", o.params, "plant parameter overrides, e.g. m1=2.5,l1=2");
  cmd.add_option("--init", o.init, "initial state by name, e.g. x=0.1,psi_dot=0 (rest 0)");
  cmd.add_option("--threshold", o.thresholds,
                 "perception thresholds by state name (paper 001 sec. 6), e.g. phi=0.002");
  cmd.add_option("--duration", o.duration, "trial length (s)")->capture_default_str();
  cmd.add_option("--seed", o.seed, "seed of the model subject's noise")->capture_default_str();
  cmd.add_option("--dt", o.dt, "physics step (s)")->capture_default_str();
  cmd.add_option("--sampling", o.sampling,
                 "zero-order-hold sampling period of the mv (s, multiple of --dt; 0 = none)")
      ->capture_default_str();
  cmd.add_option("--quantum", o.quantum, "quantization step of the mv (mv units; 0 = none)")
      ->capture_default_str();
  cmd.add_option("--saturation", o.saturation, "saturation of the mv (mv units; default none)");
  cmd.add_option("--motor-delay", o.motor_delay, "extra delay on the mv (s, multiple of --dt)")
      ->capture_default_str();
  cmd.add_option("--noise", o.noise, "motor noise standard deviation (mv units)")
      ->capture_default_str();
  cmd.add_option("--noise-period", o.noise_period, "motor noise drawn every period (s)")
      ->capture_default_str();
  cmd.add_option("--noise-interpolation", o.noise_interpolation,
                 "between the noise draws: linear (continuous) or hold (jumps every period)")
      ->capture_default_str();
}

namespace {

// The option that sets each field (sim::BudgetField's order).
std::string_view optionOf(sim::BudgetField f) {
  static constexpr std::string_view kOptions[] = {"--dt", "--duration", "--delay", "--visual-delay",
                                                  "--motor-delay"};
  return sim::enumName(f, kOptions);
}

}  // namespace

void checkTrialBudget(const sim::TrialConfig& c) {
  if (const auto e = sim::trialBudgetExcess(c)) throw UsageError(optionOf(e->field), e->message);
}

sim::TrialConfig buildTrialConfig(const TrialOptions& o) {
  sim::TrialConfig c;
  bool delayed_model = true;
  bool have_model = false;
  if (!o.model.empty()) {
    if (!o.plant.empty() || !o.actuation.empty()) {
      throw UsageError("--model", "give either --model or --plant/--actuation, not both");
    }
    const auto m = named("--model", [&] { return sim::parseModelCode(o.model); });
    c.plant = m.plant;
    c.actuation = m.actuation;
    delayed_model = m.delayed;
    have_model = true;
  } else {
    if (o.plant.empty()) throw UsageError("--model", "give --model (e.g. 1.4.2) or --plant");
    c.plant = named("--plant", [&] { return sim::parsePlantName(o.plant); });
    if (o.actuation.empty()) {
      const auto schemes = sim::supportedActuations(c.plant);
      if (schemes.size() != 1) {
        std::string accepted;
        for (sim::Actuation a : schemes) {
          accepted += (accepted.empty() ? "" : ", ") + std::string(sim::actuationName(c.plant, a));
        }
        throw UsageError("--actuation", "required for " + o.plant + "; accepted: " + accepted);
      }
      c.actuation = schemes.front();
    } else {
      c.actuation = named("--actuation", [&] { return sim::parseActuation(c.plant, o.actuation); });
    }
  }

  c.reaction_delay = parseNumber(o.delay, "--delay");
  if (c.reaction_delay < 0) throw UsageError("--delay", "must be >= 0 s");
  if (have_model && !delayed_model && c.reaction_delay != 0) {
    throw UsageError("--delay", "model " + o.model + " has no feedback delay; use " +
                                    o.model.substr(0, 4) + "2 or drop --delay");
  }
  if (have_model && delayed_model && c.reaction_delay == 0) {
    throw UsageError("--delay", "model " + o.model +
                                    " is the delayed case; give --delay > 0 "
                                    "(or use " +
                                    o.model.substr(0, 4) + "1)");
  }
  c.visual_delay = parseNumber(o.visual_delay, "--visual-delay");
  if (c.visual_delay < 0) throw UsageError("--visual-delay", "must be >= 0 s");
  c.kernel = named("--kernel", [&] { return sim::parseKernel(o.kernel); });
  if (c.kernel.kind == sim::DelayKernel::Kind::Gamma && c.reaction_delay <= 0) {
    throw UsageError("--kernel", "a gamma kernel needs --delay > 0 (its mode)");
  }
  c.params = parseAssignments(o.params, "--param");
  const auto plant = named("--param", [&] { return sim::makePlant(c.plant, c.params); });
  c.gains = parseAssignments(o.gains, "--gains");
  named("--gains", [&] { return sim::makeGains(*plant, c.actuation, c.gains); });
  c.initial = parseAssignments(o.init, "--init");
  named("--init", [&] { return sim::namedState(*plant, c.initial); });
  c.thresholds = parseAssignments(o.thresholds, "--threshold");
  for (const auto& [name, value] : c.thresholds) {
    if (plant->stateIndex(name) < 0) {
      throw UsageError("--threshold", "unknown state variable '" + name + "'");
    }
    if (value < 0) throw UsageError("--threshold", name + " must be >= 0");
  }
  c.duration = parseNumber(o.duration, "--duration");
  if (c.duration <= 0) throw UsageError("--duration", "must be > 0 s");
  c.seed = parseCount(o.seed, "--seed");
  c.dt = parseNumber(o.dt, "--dt");
  if (c.dt <= 0 || c.dt > 0.1) throw UsageError("--dt", "must be in (0, 0.1] s");
  c.actuator.sampling_period = parseNumber(o.sampling, "--sampling");
  c.actuator.quantum = parseNumber(o.quantum, "--quantum");
  if (c.actuator.quantum < 0) throw UsageError("--quantum", "must be >= 0");
  if (!o.saturation.empty()) {
    c.actuator.saturation = parseNumber(o.saturation, "--saturation");
    if (c.actuator.saturation <= 0) throw UsageError("--saturation", "must be > 0");
  }
  c.actuator.motor_delay = parseNumber(o.motor_delay, "--motor-delay");
  c.motor_noise = parseNumber(o.noise, "--noise");
  if (c.motor_noise < 0) throw UsageError("--noise", "must be >= 0");
  c.noise_period = parseNumber(o.noise_period, "--noise-period");
  if (o.noise_interpolation != "linear" && o.noise_interpolation != "hold") {
    throw UsageError("--noise-interpolation",
                     "'" + o.noise_interpolation + "' is not linear or hold");
  }
  c.noise_interpolation =
      o.noise_interpolation == "hold" ? sim::Interpolation::Hold : sim::Interpolation::Linear;
  c.actuator.servo.kind = named("--servo", [&] { return sim::parseServo(o.servo); });
  c.actuator.servo.wn = parseNumber(o.servo_wn, "--servo-wn");
  named("--servo-wn", [&] { sim::checkServo(c.actuator.servo, c.actuation, c.dt); });
  // What the trial would cost, before anything is built (sim/trial_budget.h).
  checkTrialBudget(c);
  // What is left (sampling and motor delay as whole steps, ...) is checked by the simulator.
  named("--sampling/--motor-delay/--noise-period", [&] {
    const auto r = sim::resolve(c);
    return sim::Simulation(r.plant, r.spec).stepIndex();
  });
  return c;
}

}  // namespace balance::app
