#pragma once
// A subject's identified controller (sim/analysis/identify.h) placed on the stability chart of
// the trial's plant: at the fitted total delay (tau_s + the trial's dead time, i.e. visual
// delay plus motor delay), the fitted point's rightmost characteristic root, its margins to
// the stability boundary along each gain (the others held), the fraction of the bootstrap
// replicates that are stable at their own fitted delay, and the plant's critical delay
// tau_crit (sim/analysis/critical_delay.h) beside the subject's total delay.
//
// The closed loop is the one the estimator fitted, written as a quasi-polynomial
// Delta = Q + e^(-lambda h) R (sim/analysis/quasi_polynomial.h) from the plant's
// characteristic function Delta = P0 + E sum_g gain_g B_g (characteristic.h):
//   pd:      Q = P0,            R = sum (P_i + D_i lambda) B_Pi,           h = tau_total;
//   pda:     R gains A_i lambda^2 B_Pi too (the acceleration term of the law);
//   pd-lag:  Q = P0 (1 + T lambda) (the law through 1/(1 + T lambda));
//   gamma:N: closedLoop() with the gamma kernel (mode tau_s) and the dead time.
// Stability: the spectrum (sim/analysis/spectrum.h) and the argument principle
// (argument_count.h) must agree, as `analyze roots` decides it.
//
// Digital control (a sampling period T longer than the physics step, paper 003): the loop is
// the sampled-data map G (sim/analysis/sampled_map.h, eq. 16-18) with the PD gains and the
// total delay rounded to d = round(tau_total / T) whole periods (the map needs whole periods;
// `note` says by how much it was rounded); stable when its spectral radius is < 1, the
// "rightmost root" is then the largest multiplier z and the abscissa ln|z| / T. Only `pd` is
// placed under digital control, and tau_crit is not computed for it.

#include <complex>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "sim/analysis/critical_delay.h"
#include "sim/analysis/identify.h"
#include "sim/analysis/quasi_polynomial.h"
#include "sim/analysis/stability_chart.h"

namespace balance::sim {

// The fitted closed loop at given parameters (gains in IdentifyResult::gains order and units).
struct IdentifiedLoop {
  std::shared_ptr<const Plant> plant;
  Actuation actuation = Actuation::Effort;
  ControllerModel model;
  std::vector<GainEstimate> terms;  // names, coordinates, orders, scales (values unused)
  double dead_time = 0.0;           // s, visual delay + motor delay
  Characteristic reduced;           // the characteristic function with the fitted PD gains
  double period = 0.0;              // s, digital control's sampling period (0: analogue)

  bool digital() const { return period > 0.0; }
  // Digital control: the delay in whole sampling periods for this own delay.
  int delayPeriods(double tau_s) const;

  // Throws SpecError for a trial this cannot place (no gains; digital control of another
  // model than pd).
  static IdentifiedLoop of(const TrialSamples& trial, const IdentifyResult& r);
  // The analogue loop's quasi-polynomial (throws SpecError under digital control).
  QuasiPolynomial at(double tau_s, const std::vector<double>& gains, double lag) const;
};

enum class LoopVerdict { Stable, Unstable, Marginal, Undetermined };
std::string_view loopVerdictName(LoopVerdict v);  // "stable", ...

struct LoopStability {
  LoopVerdict verdict = LoopVerdict::Undetermined;
  std::complex<double> rightmost{std::numeric_limits<double>::quiet_NaN(), 0.0};  // 1/s
  double abscissa = std::numeric_limits<double>::quiet_NaN();                     // 1/s
  int unstable = 0;  // roots right of the axis (spectrum)
};
LoopStability loopStability(const QuasiPolynomial& f);
// Either kind of loop at these parameters: the quasi-polynomial's roots, or the sampled map's
// multipliers (rightmost = the largest multiplier, abscissa = ln(radius) / T).
LoopStability loopStability(const IdentifiedLoop& loop, double tau_s,
                            const std::vector<double>& gains, double lag);

struct GainMargin {
  std::string gain;  // the estimate's name
  double value = 0.0;
  // The gain values (the others held) where stability is lost as the gain is scaled toward
  // zero (down) and away from it (up), searched within a relative change of 100 % (NaN: stable
  // all the way), and the same as relative changes (boundary / value - 1: down in [-1, 0),
  // up in (0, 1]).
  double boundary_down = std::numeric_limits<double>::quiet_NaN();
  double boundary_up = std::numeric_limits<double>::quiet_NaN();
  double rel_down = std::numeric_limits<double>::quiet_NaN();
  double rel_up = std::numeric_limits<double>::quiet_NaN();
};

struct ChartPlacement {
  bool placed = false;
  bool digital = false;  // placed by the sampled map: point.rightmost is the largest multiplier
  std::string note;      // why it was not placed, or what to beware of
  double tau_total = std::numeric_limits<double>::quiet_NaN();  // s, tau_s + dead time
  LoopStability point;
  std::vector<GainMargin> margins;  // only for a stable point
  int replicates = 0;               // bootstrap replicates placed
  double stable_fraction = std::numeric_limits<double>::quiet_NaN();
  // The plant's critical delay for a PD law of the same gains (discrete kernel: of the total
  // delay; gamma:N: of the kernel's mode with the trial's dead time), NaN when there is none.
  std::string tau_crit_verdict;  // verdictName(): "critical delay", "stabilizable at every ..."
  double tau_crit = std::numeric_limits<double>::quiet_NaN();
  double delay_ratio = std::numeric_limits<double>::quiet_NaN();  // tau_total / tau_crit
};

struct PlacementOptions {
  bool margins = true;
  bool critical_delay = true;
  double critical_tau_max = 2.0;  // s, the critical-delay scan's upper end
  int threads = 0;                // replicates shared among threads (0: both cores)
  // Remembers the plant's critical delay by its characteristic function, kernel and dead time
  // (criticalDelayKey), so the trials of one condition pay for its scan once (seconds for a
  // gamma kernel, whose optimum is found by a numerical search). nullptr: no memory.
  std::map<std::string, CriticalDelay>* critical_cache = nullptr;
};

// What the plant's critical delay depends on, as text: the characteristic function's
// coefficients (bit-exact), the kernel, the dead time and the scan's end.
std::string criticalDelayKey(const Characteristic& reduced, const CriticalDelaySpec& s);

ChartPlacement placeOnChart(const TrialSamples& trial, const IdentifyResult& r,
                            const PlacementOptions& o = {});

// The chart over two of the estimates (by index into r.gains), the others at their fitted
// values, at the fitted delay: every cell's unstable-root count and rightmost root, for the
// figure (figures/stability_figures.h). Axis ranges lo..hi in the estimates' units.
// `checkpoint`, if set, is called before each row (as IdentifyOptions::checkpoint).
ChartResult identifiedChart(const IdentifiedLoop& loop, const IdentifyResult& r, int x_gain,
                            int y_gain, double x_lo, double x_hi, double y_lo, double y_hi,
                            int points, int threads, const std::function<void()>& checkpoint = {});

}  // namespace balance::sim
