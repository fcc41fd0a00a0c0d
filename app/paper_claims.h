#pragma once
// What the papers print about each row of the stabilizability table (sim/analysis/
// stabilizability.h): data beside the engine's results, not code in sim/. The CLI sets each
// claim beside the computed row and says whether they agree; where they do not, the tests
// (tests/sim/analysis/) derive which is right.

#include <optional>
#include <string_view>

#include "sim/analysis/stabilizability.h"

namespace balance::app {

struct PaperClaim {
  std::string_view model;  // the row: "1.4.2", "stick", "reaction-wheel"
  std::string_view delay;  // "none", "discrete", "gamma:2", "digital (T = tau)"
  std::string_view text;   // the claim, with its section or equation
  bool stabilizable = false;
  double tau_crit = 0.0;   // s, the critical delay the paper gives; 0: none given
  double tolerance = 0.0;  // s, how close ours must come to it to agree
};

// The claim for a row, if a paper makes one.
std::optional<PaperClaim> paperClaim(std::string_view model, std::string_view delay);

// The row agrees with the claim: the same stabilizability, and the critical delay within the
// claim's tolerance where the paper gives one.
bool agreesWith(const sim::StabilizabilityRow& row, const PaperClaim& claim);

}  // namespace balance::app
