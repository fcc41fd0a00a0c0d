// The trial keys a protocol may set, each declared once: its name, kind, unit, range, where
// its value lives in a TrialSpec, and the text protocols/README.md shows for it. Ranges are
// the protocol's sanity limits; the simulator checks what it needs on top (parameters > 0,
// multiples of the physics step).

#include <limits>

#include "protocols/trial_keys.h"
#include "sim/model_code.h"
#include "sim/plant_registry.h"
#include "sim/spec_error.h"

namespace balance::protocols {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

KeyRange atLeast(double lo) {
  return {lo, kInf, false, false, false};
}
KeyRange above(double lo) {
  return {lo, kInf, true, false, false};
}
KeyRange closed(double lo, double hi) {
  return {lo, hi, false, false, false};
}
KeyRange leftOpen(double lo, double hi) {
  return {lo, hi, true, false, false};
}
KeyRange any() {
  return {-kInf, kInf, false, false, false};
}

using NumberField = double& (*)(TrialSpec&);
using EntriesField = sim::NamedValues& (*)(TrialSpec&);
using TextSetter = std::string (*)(TrialSpec&, const std::string&);
using TextGetter = std::string (*)(const TrialSpec&);

TrialKey number(std::string_view path, std::string_view unit, KeyRange range, std::string_view doc,
                NumberField field, std::string_view constraint = "") {
  return {.path = path,
          .kind = KeyKind::Number,
          .unit = unit,
          .doc = doc,
          .range = range,
          .constraint = constraint,
          .number = field};
}

TrialKey choice(std::string_view path, std::vector<std::string_view> choices, std::string_view doc,
                TextSetter set, TextGetter get) {
  return {.path = path,
          .kind = KeyKind::Choice,
          .doc = doc,
          .choices = std::move(choices),
          .set_text = set,
          .get_text = get};
}

// A `linear` or `hold` choice (sim::Interpolation), stored in the config's member `Field`.
template <sim::Interpolation sim::TrialConfig::*Field>
TrialKey interpolation(std::string_view path, std::string_view doc) {
  return choice(
      path, {"linear", "hold"}, doc,
      [](TrialSpec& s, const std::string& t) {
        s.config.*Field = t == "hold" ? sim::Interpolation::Hold : sim::Interpolation::Linear;
        return std::string();
      },
      [](const TrialSpec& s) {
        return std::string(s.config.*Field == sim::Interpolation::Hold ? "hold" : "linear");
      });
}

TrialKey text(std::string_view path, std::string_view forms, std::string_view doc, TextSetter set,
              TextGetter get = nullptr) {
  return {.path = path,
          .kind = KeyKind::Text,
          .doc = doc,
          .forms = forms,
          .set_text = set,
          .get_text = get};
}

TrialKey named(std::string_view path, std::string_view unit, KeyRange range, EntryNames names,
               std::string_view entry, std::string_view example, std::string_view doc,
               EntriesField field) {
  return {.path = path,
          .kind = KeyKind::NamedNumbers,
          .unit = unit,
          .doc = doc,
          .range = range,
          .entry = entry,
          .example = example,
          .names = names,
          .entries = field};
}

TrialKey group(std::string_view path, std::string_view doc) {
  return {.path = path, .kind = KeyKind::Group, .doc = doc};
}

// A parser of sim/ that throws SpecError, as a setter's "" or message.
template <typename F>
std::string problemOf(F&& f) {
  try {
    f();
  } catch (const sim::SpecError& e) {
    return e.what();
  }
  return "";
}

const std::vector<TrialKey>& table() {
  static const std::vector<TrialKey> keys = {
      text("plant", "`ball-beam`, `pendulum-cart-beam`, `stick-cart`, `reaction-wheel`",
           "the mechanical model (README \"The models\"); required in `[defaults]` or in every "
           "condition",
           [](TrialSpec& s, const std::string& t) {
             return problemOf([&] { s.config.plant = sim::parsePlantName(t); });
           }),
      text("model_code", "`\"1.4.2\"`, ... (paper 000's 16 codes)",
           "plant and actuation by the paper's model code: model (1 ball-beam, 2 "
           "pendulum-cart-beam), scheme (1 angle, 2 velocity, 3 acceleration, 4 torque), case (1 "
           "real-time, 2 delayed feedback; a person always has a reaction delay, so the case does "
           "not constrain `visual_delay`). Instead of `plant` and `actuation`, not with them in "
           "one table",
           [](TrialSpec& s, const std::string& t) {
             return problemOf([&] {
               const sim::ModelCode m = sim::parseModelCode(t);
               s.config.plant = m.plant;
               s.actuation = std::string(sim::actuationName(m.plant, m.actuation));
             });
           }),
      text("actuation",
           "`angle`, `velocity`, `acceleration`, `torque` (see-saws); `position`, `velocity`, "
           "`acceleration`, `force` (stick); `torque` (reaction wheel)",
           "the subject's manipulated variable (paper 000 sec. 2); may be left out for the "
           "reaction wheel, whose only scheme is torque",
           [](TrialSpec& s, const std::string& t) {
             s.actuation = t;  // resolved against the plant by finalizeTrialSpec
             return std::string();
           }),
      named("params", "SI", any(), EntryNames::Parameter, "name = number", "l = 0.3",
            "plant parameters by the papers' names: `params = { m1 = 2.0, l1 = 2.0 }`, "
            "`params.l = 1.0`. Failure limits are parameters too (`x_max`, `psi_max`, "
            "`phi_max`): this is where a protocol sets its failure criterion",
            [](TrialSpec& s) -> sim::NamedValues& { return s.config.params; }),
      number("duration", "s", leftOpen(0, 3600), "trial length if the plant does not fail first",
             [](TrialSpec& s) -> double& { return s.config.duration; }),
      number("dt", "s", leftOpen(0, 0.1), "physics step",
             [](TrialSpec& s) -> double& { return s.config.dt; }),
      number("visual_delay", "s", closed(0, 10), "imposed delay between the plant and the display",
             [](TrialSpec& s) -> double& { return s.config.visual_delay; }),
      interpolation<&sim::TrialConfig::visual_interpolation>(
          "visual_interpolation", "how the delayed state is read between physics steps"),
      number("countdown", "s", closed(0, 600), "countdown before the plant starts moving",
             [](TrialSpec& s) -> double& { return s.timing.countdown; }),
      number("feedback", "s", closed(0, 600), "outcome shown after the trial",
             [](TrialSpec& s) -> double& { return s.timing.feedback; }),
      number("rest", "s", closed(0, 600), "blank pause after the feedback",
             [](TrialSpec& s) -> double& { return s.timing.rest; }),
      group("input", "the subject's device and its mapping"),
      choice(
          "input.device", {"any", "joystick", "mouse", "keyboard"}, "which device the GUI reads",
          [](TrialSpec& s, const std::string& t) {
            s.input_device = t;
            return std::string();
          },
          [](const TrialSpec& s) { return s.input_device; }),
      number("input.gain", "mv", {-1e9, 1e9, false, false, true},
             "u in [-1, 1] times this is the commanded mv: `input.gain = 10.0` gives 10 N m at "
             "full deflection",
             [](TrialSpec& s) -> double& { return s.config.mapping.gain; }),
      number("input.dead_zone", "1", {0, 1, false, true, false},
             "\\|u\\| below it reads 0, the rest rescaled to stay continuous",
             [](TrialSpec& s) -> double& { return s.config.mapping.dead_zone; }),
      group("actuator",
            "digital effects on the mv (paper 003) and the servo of the kinematic schemes"),
      number("actuator.saturation", "mv", above(0), "Q_max of paper 003 eq. 19",
             [](TrialSpec& s) -> double& { return s.config.actuator.saturation; }),
      number("actuator.quantum", "mv", atLeast(0),
             "quantization step Q_qs, paper 003 eq. 20, rounding toward zero; 0 = none",
             [](TrialSpec& s) -> double& { return s.config.actuator.quantum; }),
      number(
          "actuator.sampling_period", "s", closed(0, 10),
          "zero-order-hold sampling dt_s, paper 003 eq. 4; 0 = every step",
          [](TrialSpec& s) -> double& { return s.config.actuator.sampling_period; },
          "a multiple of `dt`"),
      number(
          "actuator.motor_delay", "s", closed(0, 10), "extra dead time on the mv",
          [](TrialSpec& s) -> double& { return s.config.actuator.motor_delay; },
          "a multiple of `dt`"),
      choice(
          "actuator.servo", {"hand", "ideal"},
          "how the see-saw (the stick's base) follows the mv under angle/position and velocity "
          "control: `hand`, through a servo of natural frequency `actuator.servo_wn` (angle: "
          "critically damped second order, velocity: first order; docs/models.md), so the motion "
          "does not depend on the device's report rate; `ideal`, the papers' schemes (the angle "
          "reached within one physics step, the velocity set at each step)",
          [](TrialSpec& s, const std::string& t) {
            return problemOf([&] { s.config.actuator.servo.kind = sim::parseServo(t); });
          },
          [](const TrialSpec& s) {
            return std::string(sim::servoName(s.config.actuator.servo.kind));
          }),
      number(
          "actuator.servo_wn", "rad/s", leftOpen(0, 2000),
          "natural frequency wn of the `hand` servo (-3 dB at 0.644 wn under angle control, "
          "lag 2/wn; velocity: lag 1/wn)",
          [](TrialSpec& s) -> double& { return s.config.actuator.servo.wn; }, "wn `dt` <= 2"),
      named("initial", "SI", any(), EntryNames::State, "state name = value (m, rad, m/s, rad/s)",
            "phi = 0.05",
            "the initial state, e.g. `initial = { x = 0.2, phi = 0.01 }`; the rest is 0",
            [](TrialSpec& s) -> sim::NamedValues& { return s.config.initial; }),
      named("initial_jitter", "SI", atLeast(0), EntryNames::State, "state name = half-width",
            "phi = 0.05",
            "each trial adds U(-w, w) to that component, drawn from the trial's seed: "
            "`initial_jitter = { x = 0.05 }`. The jittered state is what the database stores as "
            "the trial's initial state",
            [](TrialSpec& s) -> sim::NamedValues& { return s.initial_jitter; }),
      group("success", "when a trial that did not fall counts as a success"),
      choice(
          "success.mode", {"survive", "hold"},
          "`survive`: no failure within `duration` (\"upright for 30 s\"): `succeeded` at the "
          "end. `hold`: every bound of `success.within` held without a break for `success.hold` "
          "(\"ball within 5 cm of centre for 3 s\"): `succeeded` at that moment, `timed_out` at "
          "`duration` otherwise",
          [](TrialSpec& s, const std::string& t) {
            s.success.mode =
                t == "hold" ? SuccessCriterion::Mode::Hold : SuccessCriterion::Mode::Survive;
            return std::string();
          },
          [](const TrialSpec& s) { return successModeName(s.success.mode); }),
      number(
          "success.hold", "s", leftOpen(0, 3600), "`hold` only: how long the bounds must hold",
          [](TrialSpec& s) -> double& { return s.success.hold; }, "at most `duration`"),
      named("success.within", "SI", above(0), EntryNames::State, "state name = bound", "x = 0.05",
            "`hold` only: \\|state\\| <= bound, e.g. `success = { mode = \"hold\", within = { x "
            "= 0.05 }, hold = 3.0 }`",
            [](TrialSpec& s) -> sim::NamedValues& { return s.success.within; }),
      group("model",
            "the model subject, who plays with `balancelab run --input model` (a protocol "
            "without it can still be run by people)"),
      named("model.gains", "", any(), EntryNames::Gain, "gain name = value", "P = 1.3, D = 0.1",
            "the delayed PD law's gains by the papers' names and signs (README \"Gains\"): `Px, "
            "Dx, Ppsi, Dpsi, Pphi, Dphi`; `P, D` for the stick's angle; `pphi, dphi, dpsi` "
            "(scaled, paper 003 eq. 6-7) for the reaction wheel. Replaced as a whole by a "
            "condition",
            [](TrialSpec& s) -> sim::NamedValues& { return s.config.gains; }),
      number("model.reaction_delay", "s", closed(0, 10),
             "the model's own delay tau, on top of `visual_delay` (it perceives the displayed "
             "state); with a gamma kernel, the weight's mode",
             [](TrialSpec& s) -> double& { return s.config.reaction_delay; }),
      text(
          "model.kernel", "`discrete` or `gamma:N`", "the delay kernel (paper 001 eq. 2.3)",
          [](TrialSpec& s, const std::string& t) {
            return problemOf([&] { s.config.kernel = sim::parseKernel(t); });
          },
          [](const TrialSpec& s) { return sim::formatKernel(s.config.kernel); }),
      number("model.noise", "mv", atLeast(0),
             "standard deviation of Gaussian motor noise, seeded by the trial's seed",
             [](TrialSpec& s) -> double& { return s.config.motor_noise; }),
      number(
          "model.noise_period", "s", leftOpen(0, 10), "the white noise is drawn every period",
          [](TrialSpec& s) -> double& { return s.config.noise_period; }, "a multiple of `dt`"),
      interpolation<&sim::TrialConfig::noise_interpolation>(
          "model.noise_interpolation",
          "between the draws every `noise_period`: `linear`, straight lines from one draw to "
          "the next (continuous: no jump for the see-saw to follow), or `hold`, each draw held "
          "for the period (it jumps; the noise before issue 18)"),
      number("model.noise_tau", "s", closed(0, 100),
             "coloured motor noise instead of held noise: an Ornstein-Uhlenbeck process (white "
             "noise through a first-order low-pass of this time constant) of standard deviation "
             "`model.noise`, stepped every physics step; `noise_period` is then not used. 0: "
             "white noise drawn every `noise_period`",
             [](TrialSpec& s) -> double& { return s.config.noise_tau; }),
      number("model.output_lag", "s", closed(0, 10),
             "a first-order lag of this time constant (a neuromuscular lag) on the model's "
             "command, noise included. 0: none",
             [](TrialSpec& s) -> double& { return s.config.output_lag; }),
      named("model.thresholds", "SI", atLeast(0), EntryNames::State, "state name = threshold",
            "phi = 0.05",
            "perception thresholds (paper 001 sec. 6): below it a perceived component reads 0",
            [](TrialSpec& s) -> sim::NamedValues& { return s.config.thresholds; }),
  };
  return keys;
}

}  // namespace

std::span<const TrialKey> trialKeys() {
  return table();
}

}  // namespace balance::protocols
