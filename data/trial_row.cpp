#include "data/trial_row.h"

#include <cmath>
#include <stdexcept>

#include "data/trial_config_json.h"
#include "sim/gains.h"
#include "sim/spec_error.h"

namespace balance::data {

namespace {

int indexOf(const auto& names, const std::string& name) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (name == names[i]) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

std::string interpolationName(sim::Interpolation i) {
  return i == sim::Interpolation::Linear ? "linear" : "hold";
}

sim::Interpolation parseInterpolation(const std::string& name) {
  if (name == "linear") return sim::Interpolation::Linear;
  if (name == "hold") return sim::Interpolation::Hold;
  throw sim::SpecError("unknown interpolation '" + name + "'; accepted: linear, hold");
}

TrialRow makeTrialRow(const protocols::TrialInfo& info) {
  const sim::TrialConfig& c = info.config;
  const sim::ResolvedTrial resolved = sim::resolve(c);
  const sim::Plant& plant = *resolved.plant;

  TrialRow row;
  row.info = info;
  row.config_json = trialConfigToJson(c);
  row.plant = std::string(sim::plantName(c.plant));
  row.actuation = std::string(sim::actuationName(c.plant, c.actuation));
  row.mv_unit = sim::manipulatedUnit(c.plant, c.actuation);
  row.kernel = sim::formatKernel(c.kernel);
  row.interpolation = interpolationName(c.visual_interpolation);
  row.seed = std::to_string(c.seed);
  if (std::isfinite(c.actuator.saturation)) row.saturation = c.actuator.saturation;

  if (resolved.spec.model) {
    const sim::Gains& g = resolved.spec.model->gains;
    const int driven = sim::kinematicOrder(c.actuation) >= 0 ? plant.drivenCoordinate() : -1;
    const auto coords = plant.coordinates();
    for (int i = 0; i < plant.dof(); ++i) {
      if (i == driven) continue;
      const std::string name(coords[i].name);
      const int p = indexOf(kGainColumns, "P" + name);
      const int d = indexOf(kGainColumns, "D" + name);
      if (p < 0 || d < 0) throw std::logic_error("no gain column for coordinate " + name);
      row.gains[p] = g.P[i];
      row.gains[d] = g.D[i];
    }
  }
  for (const sim::ParamInfo& p : plant.params()) {
    row.params.push_back({std::string(p.name), p.value, std::string(p.unit)});
  }
  row.state_size = plant.stateSize();
  for (int i = 0; i < row.state_size; ++i) {
    const int col = indexOf(kStateColumns, plant.stateName(i));
    if (col < 0) {
      throw std::logic_error("the samples table has no column for state '" + plant.stateName(i) +
                             "' (a schema migration is needed)");
    }
    row.column_of_state[i] = col;
  }
  return row;
}

}  // namespace balance::data
