#pragma once
// A trial's physics written down by name: what protocols, the CLI and the database store,
// and what replay rebuilds. resolve() turns it into a plant and a SimulationSpec, checking
// every name against the plant (the first bad item throws SpecError naming what is
// accepted).

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "sim/actuation.h"
#include "sim/delay_kernel.h"
#include "sim/plant_registry.h"
#include "sim/simulation.h"

namespace balance::sim {

using NamedValues = std::vector<std::pair<std::string, double>>;

struct TrialConfig {
  PlantKind plant = PlantKind::StickCart;
  ParamOverrides params;  // plant parameter overrides by name (m1, l, ...)
  Actuation actuation = Actuation::Effort;
  double dt = 1e-3;           // s
  double duration = 20.0;     // s, trial length if the plant does not fail first
  double visual_delay = 0.0;  // s
  Interpolation visual_interpolation = Interpolation::Linear;
  InputMapping mapping;
  ActuatorSpec actuator;

  bool model_subject = true;    // the model subject plays (else a device or script)
  NamedValues gains;            // by the papers' names (sim/gains.h)
  double reaction_delay = 0.0;  // s, the model subject's own delay (kernel tau)
  DelayKernel kernel;           // discrete or gamma:n
  NamedValues thresholds;       // perception thresholds by state name (phi, phi_dot, ...)
  double motor_noise = 0.0;     // mv units
  double noise_period = 0.01;   // s, white noise drawn every period
  // Between the draws: linear (continuous, the default) or hold (jumps; records before
  // issue 18). sim/subject_model.h.
  Interpolation noise_interpolation = Interpolation::Linear;
  double noise_tau = 0.0;   // s, coloured (OU) noise time constant; 0 = white
  double output_lag = 0.0;  // s, first-order lag on the model's command; 0 = none
  std::uint64_t seed = 1;   // seeds the model's noise

  NamedValues initial;  // initial state by state name (x, psi_dot, ...); rest zero
};

struct ResolvedTrial {
  std::shared_ptr<const Plant> plant;
  SimulationSpec spec;
};

ResolvedTrial resolve(const TrialConfig& c);

// A state from name = value pairs (state names: x, psi, phi, x_dot, ...). Throws SpecError.
State namedState(const Plant& p, const NamedValues& values);

// "discrete" or "gamma:N". Throws SpecError.
DelayKernel parseKernel(const std::string& text);
std::string formatKernel(const DelayKernel& k);

}  // namespace balance::sim
