#include "sim/trial_config.h"

#include <cmath>
#include <cstdio>

#include "sim/gains.h"
#include "sim/spec_error.h"

namespace balance::sim {

namespace {

std::string acceptedStateNames(const Plant& p) {
  std::string s;
  for (int i = 0; i < p.stateSize(); ++i) s += (i ? ", " : "") + p.stateName(i);
  return s;
}

int requireStateIndex(const Plant& p, const std::string& name, const char* what) {
  const int i = p.stateIndex(name);
  if (i < 0) {
    throw SpecError(std::string("unknown ") + what + " '" + name + "' for plant " +
                    std::string(plantName(p.kind())) + "; accepted: " + acceptedStateNames(p));
  }
  return i;
}

}  // namespace

State namedState(const Plant& p, const NamedValues& values) {
  State s = State::Zero(p.stateSize());
  for (const auto& [name, value] : values) {
    const int i = requireStateIndex(p, name, "state variable");
    if (!std::isfinite(value)) throw SpecError("initial " + name + " is not a finite number");
    s[i] = value;
  }
  return s;
}

ResolvedTrial resolve(const TrialConfig& c) {
  ResolvedTrial r;
  r.plant = makePlant(c.plant, c.params);
  if (!std::isfinite(c.duration) || c.duration <= 0.0) {
    throw SpecError("trial duration must be a finite number > 0 s");
  }
  // A trial shorter than one physics step would run no step and report success.
  if (std::isfinite(c.dt) && c.dt > 0.0 && c.duration < c.dt) {
    char b[160];
    std::snprintf(b, sizeof b,
                  "trial duration %g s is shorter than one physics step (dt = %g s): give at "
                  "least one step",
                  c.duration, c.dt);
    throw SpecError(b);
  }
  SimulationSpec& s = r.spec;
  s.actuation = c.actuation;
  s.dt = c.dt;
  s.visual_delay = c.visual_delay;
  s.visual_interpolation = c.visual_interpolation;
  s.mapping = c.mapping;
  s.actuator = c.actuator;
  s.initial = namedState(*r.plant, c.initial);
  if (c.model_subject) {
    SubjectModelSpec m;
    m.gains = makeGains(*r.plant, c.actuation, c.gains);
    m.reaction_delay = c.reaction_delay;
    m.kernel = c.kernel;
    for (const auto& [name, value] : c.thresholds) {
      m.threshold[requireStateIndex(*r.plant, name, "threshold variable")] = value;
    }
    m.motor_noise = c.motor_noise;
    m.noise_period = c.noise_period;
    m.noise_interpolation = c.noise_interpolation;
    m.noise_tau = c.noise_tau;
    m.output_lag = c.output_lag;
    m.seed = c.seed;
    s.model = m;
  }
  return r;
}

DelayKernel parseKernel(const std::string& text) {
  DelayKernel k;
  if (text == "discrete") return k;
  if (text.rfind("gamma:", 0) == 0) {
    const std::string n = text.substr(6);
    char* end = nullptr;
    const long v = std::strtol(n.c_str(), &end, 10);
    if (!n.empty() && end != nullptr && *end == '\0' && v >= 1 && v <= 1000) {
      k.kind = DelayKernel::Kind::Gamma;
      k.n = static_cast<int>(v);
      return k;
    }
  }
  throw SpecError("unknown kernel '" + text +
                  "'; accepted: discrete, gamma:N with N an integer from 1 to 1000");
}

std::string formatKernel(const DelayKernel& k) {
  return k.kind == DelayKernel::Kind::Discrete ? "discrete" : "gamma:" + std::to_string(k.n);
}

}  // namespace balance::sim
