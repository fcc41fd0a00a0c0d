#include "sim/analysis/gain_axis.h"

#include "sim/spec_error.h"

namespace balance::sim {

GainAxis gainAxis(const Plant& plant, Actuation a, const std::string& name) {
  std::string accepted;
  for (const auto& info : gainTable(plant, a)) {
    if (info.name == name) return {info.name, info.coordinate, info.order, info.scale};
    accepted += (accepted.empty() ? "" : ", ") + info.name;
  }
  throw SpecError("unknown gain '" + name + "' for this model; accepted: " + accepted);
}

std::string primaryGainName(const Plant& plant, Actuation a, const GainAxis& ax) {
  for (const auto& info : gainTable(plant, a)) {
    if (!info.alias && info.coordinate == ax.coordinate && info.order == ax.order) return info.name;
  }
  return ax.name;
}

}  // namespace balance::sim
