#include "data/sample_columns.h"

#include <cmath>

#include "data/trial_config_json.h"
#include "sim/trial_config.h"

namespace balance::data {

std::string stateUnit(int c) {
  const std::string coordinate = c % 3 == 0 ? "m" : "rad";  // x; psi, phi
  return c < 3 ? coordinate : coordinate + "/s";
}

std::vector<SampleColumn> sampleColumnsOf(const TrialRecord& t) {
  using Src = SampleColumn::Source;
  std::vector<SampleColumn> out = {{"step", "", Src::Step},
                                   {"t", "s", Src::T},
                                   {"input", "1", Src::Input},
                                   {"mv_cmd", t.mv_unit, Src::MvCmd},
                                   {"mv", t.mv_unit, Src::Mv}};
  std::array<bool, 6> has{};
  try {
    const sim::ResolvedTrial r = sim::resolve(trialConfigFromJson(t.config_json));
    for (int i = 0; i < r.plant->stateSize(); ++i) {
      for (int c = 0; c < 6; ++c) {
        if (r.plant->stateName(i) == kStateColumns[c]) has[c] = true;
      }
    }
  } catch (const std::exception&) {
    has.fill(true);  // written by another version: keep every column rather than guess
  }
  for (int c = 0; c < 6; ++c) {
    if (has[c]) out.push_back({kStateColumns[c], stateUnit(c), Src::State, c});
  }
  for (int c = 0; c < 6; ++c) {
    if (has[c]) {
      out.push_back(
          {std::string("perceived_") + kStateColumns[c], stateUnit(c), Src::Perceived, c});
    }
  }
  return out;
}

double sampleValue(const StoredSample& s, const SampleColumn& c) {
  using Src = SampleColumn::Source;
  switch (c.source) {
    case Src::Step:
      return static_cast<double>(s.step);
    case Src::T:
      return s.t;
    case Src::Input:
      return s.input;
    case Src::MvCmd:
      return s.mv_cmd;
    case Src::Mv:
      return s.mv;
    case Src::State:
      return s.has_state[c.state] ? s.state[c.state] : std::nan("");
    case Src::Perceived:
      return s.has_perceived[c.state] ? s.perceived[c.state] : std::nan("");
  }
  return std::nan("");
}

}  // namespace balance::data
