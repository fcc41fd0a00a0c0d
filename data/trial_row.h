#pragma once
// A trial's row as the database stores it: the protocol's description (TrialInfo), the full
// physics as JSON, and the typed columns derived from it (plant, actuation, delays, gains in
// physical units by coordinate, every plant parameter). Built on the caller's thread in
// beginTrial (so a bad config throws there), written by the writer thread.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "protocols/trial_sink.h"
#include "sim/types.h"

namespace balance::data {

// The samples table's state columns, in schema order (data/schema.sql). Every plant's
// coordinates are among x, psi, phi.
inline constexpr std::array<const char*, 6> kStateColumns = {"x",     "psi",     "phi",
                                                             "x_dot", "psi_dot", "phi_dot"};
// The trials table's gain columns: "P"/"D" + coordinate, physical units.
inline constexpr std::array<const char*, 6> kGainColumns = {"Px", "Dx", "Ppsi", "Dpsi", "Pphi", "Dphi"};

struct TrialParam {
  std::string name;
  double value;
  std::string unit;
};

struct TrialRow {
  protocols::TrialInfo info;
  std::string config_json;
  std::string plant;
  std::string actuation;
  std::string mv_unit;
  std::string kernel;
  std::string interpolation;
  std::string seed;                                  // decimal
  std::optional<double> saturation;                  // none when infinite
  std::array<std::optional<double>, 6> gains;        // kGainColumns order
  std::vector<TrialParam> params;
  // column_of_state[i]: the kStateColumns index of state component i.
  std::array<int, sim::kMaxState> column_of_state{};
  int state_size = 0;
};

// Throws sim::SpecError for a config that cannot be simulated, std::logic_error for a plant
// whose coordinates the schema lacks.
TrialRow makeTrialRow(const protocols::TrialInfo& info);

// "linear" / "hold".
std::string interpolationName(sim::Interpolation i);
sim::Interpolation parseInterpolation(const std::string& name);

}  // namespace balance::data
