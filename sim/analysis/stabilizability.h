#pragma once
// Which models can be stabilized by the delayed PD law, how well, and up to which delay:
// the 16 models of paper 000 (section 5, Fig. 15), the stick of paper 001 with the discrete
// and the gamma (n = 2) delay, and the reaction wheel of paper 003 under analogue and digital
// control. Every verdict comes from the engine, with the method that decided it
// (sim/analysis/method.h):
//   AnySpectrum: without delay, the gains span every coefficient below the leading one;
//   GaussLucas / HurwitzSign: proofs that nothing without delay is stable
//     (sim/analysis/polynomial_bounds.h); GaussLucasMultipliers: the same for the digital map;
//   MaximalMultiplicity: the verified optimum and its critical delay
//     (sim/analysis/critical_delay.h);
//   NumericalSearch: the best found, at several delays (an upper bound on the optimum).
// The papers' own claims are not here: sim/ computes, and the CLI sets them beside the rows
// (app/paper_claims.h).
// Under a delay the gains are split by the degree of their term against P0's: those below
// keep the equation retarded, those equal make it neutral (analysed with the chain's
// asymptote), those above make it advanced (set to zero, and said so).

#include <string>
#include <vector>

#include "sim/analysis/gain_search.h"
#include "sim/analysis/method.h"
#include "sim/gains.h"

namespace balance::sim {

struct StabilizabilityRow {
  std::string model;      // "1.4.2", "stick", "reaction-wheel"
  std::string plant;      // plant name
  std::string actuation;  // scheme name
  std::string delay;      // "none", "discrete", "gamma:2", "digital (T = tau)"
  std::string gains;      // the gains analysed ("Px, Dx, ...")
  std::string type;       // retarded / neutral / advanced, and which gains make it so
  bool stabilizable = false;
  std::string verdict;    // one line
  double tau_crit = 0.0;  // s; +inf: every delay; 0: none
  double tau = 0.0;       // s, delay of `best`
  double best = 0.0;      // best spectral abscissa (1/s), or spectral radius (digital)
  std::vector<std::pair<std::string, double>> best_gains;  // at `tau`, by name
  Method method = Method::None;
  std::string detail;  // the proof or the search's extent
  int controllability_rank = 0;
  int state_size = 0;
};

struct StabilizabilityOptions {
  SearchOptions search;
  double report_delay = 0.1;  // s, delay at which `best` is reported for delayed models
  // Only these rows ("1.4.2", "stick", "reaction-wheel"; empty = all), in the table's order.
  std::vector<std::string> only;
};

std::vector<StabilizabilityRow> stabilizabilityTable(const StabilizabilityOptions& o);

}  // namespace balance::sim
