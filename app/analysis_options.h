#pragma once
// The options `balancelab analyze` shares with `simulate` (app/trial_options.h) to describe a
// model: --model or --plant/--actuation, --delay, --kernel, --visual-delay, --motor-delay,
// --param, --sampling, --gains; and what the analysis makes of them: the plant, its
// characteristic function, the loop's delays, and digital control if --sampling is given.
// Only the options an analysis uses are registered, so nothing is silently ignored.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/trial_options.h"
#include "sim/analysis/characteristic.h"
#include "sim/analysis/gain_axis.h"
#include "sim/analysis/quasi_polynomial.h"
#include "sim/analysis/stability_chart.h"

namespace CLI {
class App;
}

namespace balance::app {

struct ModelOptionSet {
  bool gains = true;       // --gains
  bool sampling = true;    // --sampling
  bool nonlinear = false;  // --quantum, --saturation, --init, --duration (sweeps)
};

void addModelOptions(CLI::App& cmd, TrialOptions& o, ModelOptionSet which);

struct AnalysisModel {
  sim::TrialConfig config;
  std::shared_ptr<const sim::Plant> plant;
  sim::Actuation actuation = sim::Actuation::Effort;
  sim::ServoSpec servo;                   // --servo, --servo-wn (kinematic schemes)
  sim::Characteristic characteristic;     // full (characteristic()), the servo included
  sim::LoopDelay delay;                   // reaction delay + dead time (visual + motor delay)
  std::optional<sim::Sampling> sampling;  // digital control
  sim::Gains gains;                       // --gains, physical units
  std::string label;                      // "model 1.4.2" or "stick-cart, force"
};

// Throws UsageError naming the option at fault.
AnalysisModel buildAnalysisModel(const TrialOptions& o);

// The gains of --gains (and others) by primary name, in physical units.
std::vector<std::string> activeGainNames(const AnalysisModel& m, const sim::Gains& g,
                                         const std::vector<sim::GainAxis>& axes);

// "Px:-30:0:200" -> axis and range; "Px" alone when ranges are optional (n = 0, lo = hi = 0).
struct AxisRange {
  sim::GainAxis gain;
  double lo = 0.0, hi = 0.0;
  int n = 0;
};
AxisRange parseAxis(const AnalysisModel& m, const std::string& text, const std::string& option,
                    bool require_range);

// "Px [N/m]" for axis labels.
std::string axisLabel(const sim::Plant& p, sim::Actuation a, const sim::GainAxis& ax);

// How the analysis takes the driven coordinate under angle/velocity control (sim/servo.h):
// "hand" (the servo's states included), "ideal" (the papers' scheme), "" when the scheme has
// no servo (torque/force, acceleration). `modelled` false: this analysis ignores the servo.
std::string servoLabel(const AnalysisModel& m, bool modelled = true);
// The line the text output prints for it ("" when servoLabel is ""), e.g. "actuator: the hand
// servo, wn = 100 rad/s, included in the analysis".
std::string servoLine(const AnalysisModel& m, bool modelled = true);

// Describes the loop's delay for output ("discrete 0.08 s", "gamma:2, mode 0.05 s").
std::string delayDescription(const AnalysisModel& m);

}  // namespace balance::app
