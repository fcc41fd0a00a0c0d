#include "app/analysis_options.h"

#include <CLI/CLI.hpp>
#include <cmath>

#include "app/analyze_commands.h"
#include "app/cli_util.h"
#include "sim/gains.h"
#include "sim/spec_error.h"
#include "sim/trial_budget.h"

namespace balance::app {

void addModelOptions(CLI::App& cmd, TrialOptions& o, ModelOptionSet which) {
  addPlantOptions(cmd, o);
  addServoOptions(cmd, o);
  cmd.add_option(
         "--delay", o.delay,
         "feedback delay tau (s); with --kernel gamma:N the weight's mode (paper 001 eq. 2.3)")
      ->capture_default_str();
  cmd.add_option("--kernel", o.kernel, "delay kernel: discrete, or gamma:N (paper 001 eq. 2.3)")
      ->capture_default_str();
  cmd.add_option("--visual-delay", o.visual_delay, "extra dead time between plant and display (s)")
      ->capture_default_str();
  cmd.add_option("--motor-delay", o.motor_delay, "extra dead time on the manipulated variable (s)")
      ->capture_default_str();
  cmd.add_option("--param", o.params, "plant parameter overrides, e.g. m1=2.5,l1=2");
  if (which.gains) {
    cmd.add_option("--gains", o.gains,
                   "PD gains by the papers' names, e.g. Px=-20,Dx=-5 (units in simulate --help)");
  }
  if (which.sampling) {
    cmd.add_option(
           "--sampling", o.sampling,
           "digital control: zero-order-hold sampling period T (s); the delays must be whole "
           "periods (paper 003 eq. 15-18)")
        ->capture_default_str();
  }
  if (which.nonlinear) {
    cmd.add_option("--quantum", o.quantum,
                   "quantization step of the mv (mv units, paper 003 eq. 20)")
        ->capture_default_str();
    cmd.add_option("--saturation", o.saturation,
                   "saturation of the mv (mv units, paper 003 eq. 19)");
    cmd.add_option("--init", o.init,
                   "initial state by name (default: phi=0.01, or x=0.01 without phi)");
    cmd.add_option("--duration", o.duration, "simulated time per grid point (s)")
        ->capture_default_str();
  }
}

AnalysisModel buildAnalysisModel(const TrialOptions& o) {
  AnalysisModel m;
  TrialOptions checked = o;
  // The trial checks need a sampling period that is a whole number of physics steps; the
  // analysis itself is exact, so check against a fine step.
  checked.dt = "0.0001";
  // Only a sweep simulates (--duration per grid point, in steps of the sampling period):
  // its cost is checked below, not against the fine step.
  checked.duration = "1";
  m.config = buildTrialConfig(checked);
  m.plant = sim::makePlant(m.config.plant, m.config.params);
  m.actuation = m.config.actuation;
  m.servo = m.config.actuator.servo;
  m.characteristic = sim::characteristic(*m.plant, m.actuation, m.servo);
  m.gains = sim::makeGains(*m.plant, m.actuation, m.config.gains);
  m.delay.kernel = m.config.kernel;
  m.delay.tau = m.config.reaction_delay;
  m.delay.dead_time = m.config.visual_delay + m.config.actuator.motor_delay;
  m.label = !o.model.empty() ? "model " + o.model
                             : std::string(sim::plantName(m.config.plant)) + ", " +
                                   std::string(sim::actuationName(m.config.plant, m.actuation));
  const double T = m.config.actuator.sampling_period;
  if (T > 0.0) {
    if (m.delay.kernel.kind != sim::DelayKernel::Kind::Discrete) {
      throw UsageError("--kernel", "digital control (--sampling) takes a discrete delay only");
    }
    const double total = m.delay.tau + m.delay.dead_time;
    const double periods = total / T;
    if (std::abs(periods - std::round(periods)) > 1e-9 * std::max(1.0, periods)) {
      throw UsageError("--sampling", "the total delay " + std::to_string(total) +
                                         " s is not a whole number of sampling periods of " +
                                         std::to_string(T) +
                                         " s; paper 003 uses --delay equal to --sampling");
    }
    m.sampling = sim::Sampling{T, static_cast<int>(std::lround(periods))};
  }
  m.config.duration = parseNumber(o.duration, "--duration");
  if (m.config.duration <= 0) throw UsageError("--duration", "must be > 0 s");
  if (T > 0.0 && m.config.duration / T > sim::kMaxTrialSteps) {
    throw UsageError("--duration",
                     o.duration + " s makes " + std::to_string(m.config.duration / T) +
                         " sampling periods per grid point; the limit is " +
                         std::to_string(sim::kMaxTrialSteps) + ": choose a shorter duration");
  }
  if (m.delay.kernel.kind == sim::DelayKernel::Kind::Gamma && !(m.delay.tau > 0.0)) {
    throw UsageError("--kernel", "a gamma kernel needs --delay > 0 (its mode)");
  }
  return m;
}

std::string servoLabel(const AnalysisModel& m, bool modelled) {
  const int r = sim::kinematicOrder(m.actuation);
  if (r != 0 && r != 1) return "";
  return modelled && m.servo.kind == sim::ServoKind::Hand ? "hand" : "ideal";
}

std::string servoLine(const AnalysisModel& m, bool modelled) {
  const std::string label = servoLabel(m, modelled);
  if (label.empty()) return "";
  if (label == "hand") {
    return "actuator: the hand servo, wn = " + formatNumber(m.servo.wn, 6) +
           " rad/s, included in the analysis (--servo ideal: the papers' scheme)";
  }
  if (m.servo.kind == sim::ServoKind::Hand) {
    return "actuator: this analysis takes the papers' ideal scheme; the hand servo that simulate "
           "uses by default is not modelled here";
  }
  return "actuator: the papers' ideal scheme (--servo ideal)";
}

std::vector<std::string> activeGainNames(const AnalysisModel& m, const sim::Gains& g,
                                         const std::vector<sim::GainAxis>& axes) {
  return sim::activeGains(*m.plant, m.actuation, g, axes);
}

AxisRange parseAxis(const AnalysisModel& m, const std::string& text, const std::string& option,
                    bool require_range) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t colon = text.find(':', start);
    parts.push_back(
        text.substr(start, colon == std::string::npos ? std::string::npos : colon - start));
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  AxisRange r;
  r.gain = named(option, [&] { return sim::gainAxis(*m.plant, m.actuation, parts[0]); });
  if (parts.size() == 1 && !require_range) return r;
  if (parts.size() != 4 && !(parts.size() == 3 && !require_range)) {
    throw UsageError(option, "'" + text + "' is not NAME:LOW:HIGH:POINTS (e.g. Px:-30:0:200)");
  }
  r.lo = parseNumber(parts[1], option);
  r.hi = parseNumber(parts[2], option);
  if (!(r.hi > r.lo))
    throw UsageError(option, "empty range: HIGH must exceed LOW in '" + text + "'");
  if (parts.size() == 4) {
    const unsigned long long n = parseCount(parts[3], option);
    if (n < 2 || n > 4000)
      throw UsageError(option, "POINTS must be from 2 to 4000 in '" + text + "'");
    r.n = static_cast<int>(n);
  }
  return r;
}

std::string axisLabel(const sim::Plant& p, sim::Actuation a, const sim::GainAxis& ax) {
  for (const auto& info : sim::gainTable(p, a)) {
    if (info.name == ax.name) return info.name + " [" + info.unit + "]";
  }
  return ax.name;
}

std::string delayDescription(const AnalysisModel& m) {
  std::string s = m.delay.kernel.kind == sim::DelayKernel::Kind::Discrete
                      ? "discrete delay " + std::to_string(m.delay.tau) + " s"
                      : sim::formatKernel(m.delay.kernel) + " kernel, mode " +
                            std::to_string(m.delay.tau) + " s";
  if (m.delay.dead_time > 0.0) s += " + dead time " + std::to_string(m.delay.dead_time) + " s";
  if (m.sampling) s += ", sampled every " + std::to_string(m.sampling->period) + " s";
  return s;
}

}  // namespace balance::app
