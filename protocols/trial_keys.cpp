#include "protocols/trial_keys.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "sim/gains.h"
#include "sim/model_code.h"
#include "sim/plant_registry.h"
#include "sim/simulation.h"
#include "sim/spec_error.h"
#include "sim/trial_budget.h"

namespace balance::protocols {

namespace {

std::string fmt(double v) {
  std::ostringstream o;
  o.precision(12);
  o << v;
  return o.str();
}

std::string withUnit(std::string_view unit) {
  return unit.empty() || unit == "1" || unit == "SI" ? "" : " " + std::string(unit);
}

void setNamed(sim::NamedValues& t, const std::string& name, double v) {
  for (auto& [n, value] : t) {
    if (n == name) {
      value = v;
      return;
    }
  }
  t.emplace_back(name, v);
}

std::string stateNames(const sim::Plant& p) {
  std::string s;
  for (int i = 0; i < p.stateSize(); ++i) s += (i ? ", " : "") + p.stateName(i);
  return s;
}

std::string paramNames(const sim::Plant& p) {
  std::string s;
  for (const auto& info : p.params()) s += (s.empty() ? "" : ", ") + std::string(info.name);
  return s;
}

std::string gainNames(const std::vector<sim::GainInfo>& table) {
  std::string s;
  for (const auto& g : table) s += (s.empty() ? "" : ", ") + g.name;
  return s;
}

std::string actuationNames(sim::PlantKind k) {
  std::string s;
  for (sim::Actuation a : sim::supportedActuations(k)) {
    s += (s.empty() ? "" : ", ") + std::string(sim::actuationName(k, a));
  }
  return s;
}

std::string describe(const sim::Plant& p, sim::Actuation a) {
  return std::string(sim::plantName(p.kind())) + " under " +
         std::string(sim::actuationName(p.kind(), a)) + " control";
}

// A period that must be a whole number of physics steps.
bool wholeSteps(double period, double dt) {
  const double n = period / dt;
  return std::abs(n - std::round(n)) <= 1e-6 * std::max(1.0, n);
}

}  // namespace

std::string rangeText(const KeyRange& r) {
  std::string s;
  if (std::isinf(r.lo) && std::isinf(r.hi)) {
    s = "finite";
  } else if (std::isinf(r.hi)) {
    s = (r.lo_open ? "> " : ">= ") + fmt(r.lo);
  } else if (std::isinf(r.lo)) {
    s = (r.hi_open ? "< " : "<= ") + fmt(r.hi);
  } else {
    s = "in " + std::string(r.lo_open ? "(" : "[") + fmt(r.lo) + ", " + fmt(r.hi) +
        (r.hi_open ? ")" : "]");
  }
  if (r.nonzero) s += " and not 0";
  return s;
}

bool inRange(const KeyRange& r, double v) {
  if (!std::isfinite(v)) return false;
  if (r.lo_open ? v <= r.lo : v < r.lo) return false;
  if (r.hi_open ? v >= r.hi : v > r.hi) return false;
  return !(r.nonzero && v == 0.0);
}

const TrialKey* findTrialKey(std::string_view path) {
  for (const auto& k : trialKeys()) {
    if (k.path == path) return &k;
  }
  return nullptr;
}

const TrialKey* namedTableOf(std::string_view entry_path) {
  const auto dot = entry_path.rfind('.');
  if (dot == std::string_view::npos) return nullptr;
  const TrialKey* k = findTrialKey(entry_path.substr(0, dot));
  return k != nullptr && k->kind == KeyKind::NamedNumbers ? k : nullptr;
}

std::string setTrialKey(TrialSpec& spec, std::string_view path, const KeyValue& value) {
  const TrialKey* key = findTrialKey(path);
  const TrialKey* table_key = key == nullptr ? namedTableOf(path) : nullptr;
  if (key == nullptr && table_key == nullptr) return "unknown key '" + std::string(path) + "'";
  const TrialKey& k = key != nullptr ? *key : *table_key;
  if (key != nullptr && (k.kind == KeyKind::Group || k.kind == KeyKind::NamedNumbers)) {
    return std::string(path) + " must be a table";
  }
  const bool number = k.kind == KeyKind::Number || k.kind == KeyKind::NamedNumbers;
  if (number) {
    const double* d = std::get_if<double>(&value);
    if (d == nullptr) return std::string(path) + " must be a number" + withUnit(k.unit);
    if (!inRange(k.range, *d)) {
      return std::string(path) + " = " + fmt(*d) + " is out of range: it must be " +
             rangeText(k.range) + withUnit(k.unit);
    }
  } else {
    const std::string* t = std::get_if<std::string>(&value);
    if (t == nullptr) return std::string(path) + " must be a string";
    if (k.kind == KeyKind::Choice &&
        std::find(k.choices.begin(), k.choices.end(), *t) == k.choices.end()) {
      std::string accepted;
      for (auto c : k.choices) accepted += (accepted.empty() ? "" : ", ") + std::string(c);
      return std::string(path) + " = '" + *t + "' is not accepted; accepted: " + accepted;
    }
  }
  if (path.substr(0, 6) == "model.") spec.model_declared = true;
  if (table_key != nullptr) {
    const std::string name(path.substr(table_key->path.size() + 1));
    setNamed(table_key->entries(spec), name, std::get<double>(value));
    return "";
  }
  if (k.kind == KeyKind::Number) {
    k.number(spec) = std::get<double>(value);
    return "";
  }
  return k.set_text(spec, std::get<std::string>(value));
}

void clearNamedTable(TrialSpec& spec, std::string_view path) {
  const TrialKey* k = findTrialKey(path);
  if (k != nullptr && k->kind == KeyKind::NamedNumbers) k->entries(spec).clear();
}

bool getTrialNumber(const TrialSpec& spec, std::string_view path, double& value) {
  // The declaration's accessors take a mutable spec (one accessor serves the setter and the
  // getter); nothing is written through it here.
  TrialSpec& readable = const_cast<TrialSpec&>(spec);
  if (const TrialKey* t = namedTableOf(path)) {
    const std::string name(path.substr(t->path.size() + 1));
    for (const auto& [n, v] : t->entries(readable)) {
      if (n == name) {
        value = v;
        return true;
      }
    }
    return false;
  }
  const TrialKey* k = findTrialKey(path);
  if (k == nullptr || k->kind != KeyKind::Number) return false;
  value = k->number(readable);
  return true;
}

std::vector<KeyProblem> finalizeTrialSpec(TrialSpec& spec) {
  std::vector<KeyProblem> out;
  sim::TrialConfig& c = spec.config;
  const sim::PlantKind kind = c.plant;

  // The actuation, by name against this plant.
  bool actuation_ok = true;
  if (spec.actuation.empty()) {
    const auto schemes = sim::supportedActuations(kind);
    if (schemes.size() == 1) {
      c.actuation = schemes.front();
    } else {
      out.push_back({"plant", "no actuation given for " + std::string(sim::plantName(kind)) +
                                  "; set actuation to one of: " + actuationNames(kind)});
      actuation_ok = false;
    }
  } else {
    try {
      c.actuation = sim::parseActuation(kind, spec.actuation);
    } catch (const sim::SpecError&) {
      out.push_back({"actuation", "actuation '" + spec.actuation + "' is not a scheme of " +
                                      std::string(sim::plantName(kind)) +
                                      "; accepted: " + actuationNames(kind)});
      actuation_ok = false;
    }
  }

  // Plant parameters one by one (each problem named), then together.
  const auto nominal = sim::makePlant(kind);
  const std::vector<sim::ParamInfo> param_infos = nominal->params();
  bool params_ok = true;
  for (const auto& entry : c.params) {
    try {
      sim::makePlant(kind, {entry});
    } catch (const sim::SpecError& e) {
      const bool known =
          std::any_of(param_infos.begin(), param_infos.end(),
                      [&](const sim::ParamInfo& p) { return p.name == entry.first; });
      out.push_back({"params." + entry.first,
                     known ? std::string(e.what())
                           : "'" + entry.first + "' is not a parameter of " +
                                 std::string(sim::plantName(kind)) +
                                 "; accepted: " + paramNames(*nominal),
                     !known});
      params_ok = false;
    }
  }
  std::shared_ptr<const sim::Plant> plant = nominal;
  if (params_ok) {
    try {
      plant = sim::makePlant(kind, c.params);
    } catch (const sim::SpecError& e) {
      out.push_back({"params", e.what()});
      params_ok = false;
    }
  }

  // State names.
  const auto checkStates = [&](const sim::NamedValues& t, const std::string& table_path) {
    for (const auto& [name, v] : t) {
      if (plant->stateIndex(name) < 0) {
        out.push_back({table_path + "." + name,
                       "'" + name + "' is not a state variable of " +
                           std::string(sim::plantName(kind)) + "; accepted: " + stateNames(*plant),
                       true});
      }
    }
  };
  for (const TrialKey& k : trialKeys()) {
    if (k.names == EntryNames::State) checkStates(k.entries(spec), std::string(k.path));
  }

  // The success criterion.
  if (spec.success.mode == SuccessCriterion::Mode::Hold) {
    if (spec.success.within.empty()) {
      out.push_back({"success.mode",
                     "mode = 'hold' needs success.within (bounds by state "
                     "name, e.g. within = { x = 0.05 })"});
    }
    if (!(spec.success.hold > 0.0)) {
      out.push_back({"success.mode", "mode = 'hold' needs success.hold (s) > 0"});
    } else if (spec.success.hold > c.duration) {
      out.push_back({"success.hold",
                     "success.hold = " + fmt(spec.success.hold) +
                         " s is longer than the trial (duration = " + fmt(c.duration) + " s)"});
    }
  } else {
    if (!spec.success.within.empty()) {
      out.push_back({"success.within", "success.within is only used with mode = 'hold'"});
    }
    if (spec.success.hold != 0.0) {
      out.push_back({"success.hold", "success.hold is only used with mode = 'hold'"});
    }
  }

  // Periods that must be whole physics steps.
  if (!wholeSteps(c.actuator.sampling_period, c.dt)) {
    out.push_back(
        {"actuator.sampling_period", "sampling_period = " + fmt(c.actuator.sampling_period) +
                                         " s is not a multiple of dt = " + fmt(c.dt) + " s"});
  }
  if (!wholeSteps(c.actuator.motor_delay, c.dt)) {
    out.push_back({"actuator.motor_delay", "motor_delay = " + fmt(c.actuator.motor_delay) +
                                               " s is not a multiple of dt = " + fmt(c.dt) + " s"});
  }
  if (actuation_ok) {
    try {
      sim::checkServo(c.actuator.servo, c.actuation, c.dt);
    } catch (const sim::SpecError& e) {
      out.push_back({"actuator.servo_wn", e.what()});
    }
  }

  // The model subject.
  if (spec.model_declared) {
    if (c.gains.empty()) {
      out.push_back({"model",
                     "the model subject needs model.gains (e.g. gains = { P = 1.3, "
                     "D = 0.1 })"});
    } else if (actuation_ok) {
      const auto gains = sim::gainTable(*plant, c.actuation);
      bool names_ok = true;
      for (const auto& [name, v] : c.gains) {
        if (std::none_of(gains.begin(), gains.end(),
                         [&](const sim::GainInfo& g) { return g.name == name; })) {
          out.push_back({"model.gains." + name,
                         "'" + name + "' is not a gain of " + describe(*plant, c.actuation) +
                             "; accepted: " + gainNames(gains),
                         true});
          names_ok = false;
        }
      }
      if (names_ok) {
        try {
          sim::makeGains(*plant, c.actuation, c.gains);
        } catch (const sim::SpecError& e) {
          out.push_back({"model.gains", e.what()});
        }
      }
    }
    if (c.kernel.kind == sim::DelayKernel::Kind::Gamma && !(c.reaction_delay > 0.0)) {
      out.push_back({"model.kernel", "a gamma kernel needs model.reaction_delay > 0 (its mode)"});
    }
    if (c.motor_noise > 0.0 && c.noise_tau == 0.0 && !wholeSteps(c.noise_period, c.dt)) {
      out.push_back({"model.noise_period", "noise_period = " + fmt(c.noise_period) +
                                               " s is not a multiple of dt = " + fmt(c.dt) + " s"});
    }
  }

  // What the trial would cost (sim/trial_budget.h), before it is built below.
  if (out.empty()) {
    if (const auto e = sim::trialBudgetExcess(c)) {
      const char* key = e->field == sim::BudgetField::Dt              ? "dt"
                        : e->field == sim::BudgetField::Duration      ? "duration"
                        : e->field == sim::BudgetField::ReactionDelay ? "model.reaction_delay"
                        : e->field == sim::BudgetField::VisualDelay   ? "visual_delay"
                                                                      : "actuator.motor_delay";
      out.push_back({key, std::string(key) + " = " + e->message});
    }
  }
  // Whatever is left: build the trial once, as a session will.
  if (out.empty()) {
    try {
      sim::TrialConfig probe = c;
      probe.model_subject = spec.model_declared;
      const auto r = sim::resolve(probe);
      sim::Simulation sim(r.plant, r.spec);
    } catch (const sim::SpecError& e) {
      out.push_back({"", e.what()});
    }
  }
  return out;
}

std::string staircaseParameterProblem(const TrialSpec& spec, std::string_view parameter) {
  const std::string p(parameter);
  if (const TrialKey* t = namedTableOf(p)) {
    const std::string name = p.substr(t->path.size() + 1);
    const auto plant = sim::makePlant(spec.config.plant);
    if (t->path == "params") {
      for (const auto& info : plant->params()) {
        if (info.name == name) return "";
      }
      return "parameter '" + p + "' does not exist: " + std::string(sim::plantName(plant->kind())) +
             " has no parameter '" + name + "'; accepted: " + paramNames(*plant);
    }
    if (t->path == "initial") {
      if (plant->stateIndex(name) >= 0) return "";
      return "parameter '" + p + "' does not exist: '" + name +
             "' is not a state variable; accepted: " + stateNames(*plant);
    }
    if (t->path == "model.gains") {
      sim::Actuation a = spec.config.actuation;
      try {
        if (!spec.actuation.empty()) a = sim::parseActuation(plant->kind(), spec.actuation);
      } catch (const sim::SpecError&) {
        return "";  // the actuation itself is reported elsewhere
      }
      const auto gains = sim::gainTable(*plant, a);
      for (const auto& g : gains) {
        if (g.name == name) return "";
      }
      return "parameter '" + p + "' does not exist: '" + name + "' is not a gain of " +
             describe(*plant, a) + "; accepted: " + gainNames(gains);
    }
    return "parameter '" + p +
           "' cannot be moved by a staircase (only params.*, initial.*, "
           "model.gains.* entries and numeric keys)";
  }
  const TrialKey* k = findTrialKey(p);
  if (k != nullptr && k->kind == KeyKind::Number) return "";
  std::string accepted;
  for (const auto& key : trialKeys()) {
    if (key.kind == KeyKind::Number)
      accepted += (accepted.empty() ? "" : ", ") + std::string(key.path);
  }
  return "parameter '" + p + "' does not exist" + std::string(k != nullptr ? " as a number" : "") +
         "; accepted: " + accepted + ", params.<name>, initial.<state>, model.gains.<gain>";
}

}  // namespace balance::protocols
