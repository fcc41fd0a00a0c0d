#include "data/trial_config_json.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <utility>

#include "data/trial_row.h"
#include "sim/spec_error.h"

namespace balance::data {

namespace {

using Json = nlohmann::ordered_json;

Json number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

double toNumber(const Json& j, const std::string& key) {
  if (j.is_number()) return j.get<double>();
  if (j.is_string()) {
    const auto s = j.get<std::string>();
    if (s == "inf") return INFINITY;
    if (s == "-inf") return -INFINITY;
    if (s == "nan") return NAN;
  }
  throw ConfigJsonError("trial config: '" + key +
                        "' must be a number (or \"inf\", \"-inf\", \"nan\")");
}

Json namedValues(const sim::NamedValues& v) {
  Json a = Json::array();
  for (const auto& [name, value] : v) a.push_back(Json::array({name, number(value)}));
  return a;
}

sim::NamedValues toNamedValues(const Json& j, const std::string& key) {
  if (!j.is_array())
    throw ConfigJsonError("trial config: '" + key + "' must be a list of [name, value] pairs");
  sim::NamedValues out;
  for (const auto& p : j) {
    if (!p.is_array() || p.size() != 2 || !p[0].is_string()) {
      throw ConfigJsonError("trial config: '" + key + "' must be a list of [name, value] pairs");
    }
    out.emplace_back(p[0].get<std::string>(), toNumber(p[1], key));
  }
  return out;
}

std::string toText(const Json& j, const std::string& key) {
  if (!j.is_string()) throw ConfigJsonError("trial config: '" + key + "' must be a string");
  return j.get<std::string>();
}

bool toBool(const Json& j, const std::string& key) {
  if (!j.is_boolean()) throw ConfigJsonError("trial config: '" + key + "' must be true or false");
  return j.get<bool>();
}

// The config's plain numbers and [name, value] lists by their keys: each is read back with
// toNumber / toNamedValues.
constexpr std::pair<const char*, double sim::TrialConfig::*> kNumberFields[] = {
    {"dt", &sim::TrialConfig::dt},
    {"duration", &sim::TrialConfig::duration},
    {"visual_delay", &sim::TrialConfig::visual_delay},
    {"reaction_delay", &sim::TrialConfig::reaction_delay},
    {"motor_noise", &sim::TrialConfig::motor_noise},
    {"noise_period", &sim::TrialConfig::noise_period},
    {"noise_tau", &sim::TrialConfig::noise_tau},
    {"output_lag", &sim::TrialConfig::output_lag},
};
constexpr std::pair<const char*, sim::NamedValues sim::TrialConfig::*> kNamedValueFields[] = {
    {"gains", &sim::TrialConfig::gains},
    {"thresholds", &sim::TrialConfig::thresholds},
    {"initial", &sim::TrialConfig::initial},
};

// Calls f(key, value) for each member, rejecting keys not in `known`.
template <typename F>
void members(const Json& obj, const std::string& where, std::initializer_list<const char*> known,
             F&& f) {
  if (!obj.is_object()) throw ConfigJsonError("trial config: '" + where + "' must be an object");
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    bool ok = false;
    for (const char* k : known) ok = ok || it.key() == k;
    if (!ok) {
      std::string accepted;
      for (const char* k : known) accepted += (accepted.empty() ? "" : ", ") + std::string(k);
      throw ConfigJsonError("trial config: unknown key '" + it.key() + "' in " + where +
                            "; accepted: " + accepted);
    }
    f(it.key(), it.value());
  }
}

}  // namespace

std::string trialConfigToJson(const sim::TrialConfig& c) {
  Json j;
  j["plant"] = std::string(sim::plantName(c.plant));
  j["params"] = namedValues(c.params);
  j["actuation"] = std::string(sim::actuationName(c.plant, c.actuation));
  j["dt"] = number(c.dt);
  j["duration"] = number(c.duration);
  j["visual_delay"] = number(c.visual_delay);
  j["visual_interpolation"] = interpolationName(c.visual_interpolation);
  j["mapping"] = {{"gain", number(c.mapping.gain)}, {"dead_zone", number(c.mapping.dead_zone)}};
  j["actuator"] = {{"saturation", number(c.actuator.saturation)},
                   {"quantum", number(c.actuator.quantum)},
                   {"sampling_period", number(c.actuator.sampling_period)},
                   {"motor_delay", number(c.actuator.motor_delay)},
                   {"servo", std::string(sim::servoName(c.actuator.servo.kind))},
                   {"servo_wn", number(c.actuator.servo.wn)}};
  j["model_subject"] = c.model_subject;
  j["gains"] = namedValues(c.gains);
  j["reaction_delay"] = number(c.reaction_delay);
  j["kernel"] = sim::formatKernel(c.kernel);
  j["thresholds"] = namedValues(c.thresholds);
  j["motor_noise"] = number(c.motor_noise);
  j["noise_period"] = number(c.noise_period);
  j["noise_interpolation"] = interpolationName(c.noise_interpolation);
  j["noise_tau"] = number(c.noise_tau);
  j["output_lag"] = number(c.output_lag);
  j["seed"] = c.seed;
  j["initial"] = namedValues(c.initial);
  return j.dump();
}

sim::TrialConfig trialConfigFromJson(const std::string& text) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::parse_error& e) {
    throw ConfigJsonError(std::string("trial config: not valid JSON (") + e.what() + ")");
  }
  sim::TrialConfig c;
  // A record written before issue 18 has no servo and no noise_interpolation: it ran the
  // papers' ideal kinematic schemes and held motor noise, and replays so.
  if (!(j.is_object() && j.contains("actuator") && j["actuator"].is_object() &&
        j["actuator"].contains("servo"))) {
    c.actuator.servo.kind = sim::ServoKind::Ideal;
  }
  if (!(j.is_object() && j.contains("noise_interpolation"))) {
    c.noise_interpolation = sim::Interpolation::Hold;
  }
  // The plant first: actuation names depend on it.
  if (j.is_object() && j.contains("plant")) {
    try {
      c.plant = sim::parsePlantName(toText(j["plant"], "plant"));
    } catch (const sim::SpecError& e) {
      throw ConfigJsonError(std::string("trial config: ") + e.what());
    }
  }
  members(j, "the trial config",
          {"plant",
           "params",
           "actuation",
           "dt",
           "duration",
           "visual_delay",
           "visual_interpolation",
           "mapping",
           "actuator",
           "model_subject",
           "gains",
           "reaction_delay",
           "kernel",
           "thresholds",
           "motor_noise",
           "noise_period",
           "noise_interpolation",
           "noise_tau",
           "output_lag",
           "seed",
           "initial"},
          [&](const std::string& k, const Json& v) {
            try {
              if (k == "params") c.params = toNamedValues(v, k);
              if (k == "actuation") c.actuation = sim::parseActuation(c.plant, toText(v, k));
              for (const auto& [name, field] : kNumberFields) {
                if (k == name) c.*field = toNumber(v, k);
              }
              for (const auto& [name, field] : kNamedValueFields) {
                if (k == name) c.*field = toNamedValues(v, k);
              }
              if (k == "visual_interpolation")
                c.visual_interpolation = parseInterpolation(toText(v, k));
              if (k == "model_subject") c.model_subject = toBool(v, k);
              if (k == "kernel") c.kernel = sim::parseKernel(toText(v, k));
              if (k == "noise_interpolation")
                c.noise_interpolation = parseInterpolation(toText(v, k));
              if (k == "seed") {
                if (!v.is_number_unsigned()) {
                  throw ConfigJsonError("trial config: 'seed' must be an integer from 0 to 2^64-1");
                }
                c.seed = v.get<std::uint64_t>();
              }
            } catch (const sim::SpecError& e) {
              throw ConfigJsonError("trial config: '" + k + "': " + e.what());
            }
          });
  if (j.contains("mapping")) {
    members(j["mapping"], "mapping", {"gain", "dead_zone"},
            [&](const std::string& k, const Json& v) {
              (k == "gain" ? c.mapping.gain : c.mapping.dead_zone) = toNumber(v, "mapping." + k);
            });
  }
  if (j.contains("actuator")) {
    members(j["actuator"], "actuator",
            {"saturation", "quantum", "sampling_period", "motor_delay", "servo", "servo_wn"},
            [&](const std::string& k, const Json& v) {
              if (k == "servo") {
                try {
                  c.actuator.servo.kind = sim::parseServo(toText(v, "actuator.servo"));
                } catch (const sim::SpecError& e) {
                  throw ConfigJsonError(std::string("trial config: 'actuator.servo': ") + e.what());
                }
                return;
              }
              const double x = toNumber(v, "actuator." + k);
              if (k == "servo_wn") c.actuator.servo.wn = x;
              if (k == "saturation") c.actuator.saturation = x;
              if (k == "quantum") c.actuator.quantum = x;
              if (k == "sampling_period") c.actuator.sampling_period = x;
              if (k == "motor_delay") c.actuator.motor_delay = x;
            });
  }
  return c;
}

}  // namespace balance::data
