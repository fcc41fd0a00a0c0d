#pragma once
// Stability charts over two gains with the others fixed (paper 000 Fig. 3-14, paper 001
// Fig. 3-4, paper 003 Fig. 2, 5, 6): at every grid point, the rightmost characteristic root
// (analogue control: sim/analysis/spectrum.h) or the largest multiplier (digital control:
// sim/analysis/sampled_map.h), and the number of unstable roots (multipliers).
//
// Rows are shared among threads by an atomic row counter. Analogue charts are computed by
// continuation along each row by default (sim/analysis/continued_spectrum.h): a row's first
// point from scratch, each next one from its left neighbour's roots with the certificate of
// sim/analysis/line_count.h, or from scratch where that certificate cannot be had. A point's
// result depends only on its row, never on the thread count, the order or which rows are
// computed (shards). ChartMethod::Scratch analyses every point from scratch (the reference).

#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "sim/analysis/characteristic.h"
#include "sim/analysis/gain_axis.h"
#include "sim/analysis/quasi_polynomial.h"
#include "sim/analysis/spectrum.h"

namespace balance::sim {

struct ChartAxis {
  GainAxis gain;
  double lo = 0.0, hi = 1.0;  // axis units
  int n = 2;                  // grid points, lo and hi included
  double value(int i) const { return n == 1 ? lo : lo + (hi - lo) * i / (n - 1); }
};

struct Sampling {
  double period = 0.0;  // s, zero-order-hold period T
  int delay_steps = 1;  // d: the mv held over [t_i, t_i+1) is computed from x(t_i - d T)
};

struct ChartCell {
  double x = 0.0, y = 0.0;  // axis units
  double abscissa = 0.0;    // 1/s: max Re lambda (analogue), or ln(spectral radius) / T
  double radius = 0.0;      // digital: spectral radius of G (1); analogue: unused
  int unstable =
      0;  // roots (multipliers) right of the axis (outside the circle); -1 = infinitely many
  bool certified = true;     // analogue: sim/analysis/spectrum.h's certificate
  bool on_boundary = false;  // a root on the axis (a multiplier on the circle) to 1e-9
  DelayType type = DelayType::Retarded;
  std::complex<double> rightmost;  // the rightmost root (largest multiplier)
  int rejected = 0;
};

enum class ChartMethod {
  Continuation,  // continued from the row's previous point where certified (analogue only)
  Scratch,       // every point from scratch (sim/analysis/spectrum.h)
};

struct ChartSpec {
  Characteristic ch;             // the full characteristic function (characteristic())
  const Plant* plant = nullptr;  // needed for digital control (its state space)
  Actuation actuation = Actuation::Effort;
  ServoSpec servo{ServoKind::Ideal, kHandServoWn};  // digital control's state space (sim/servo.h)
  Gains fixed;                                      // physical units; the axes' entries are ignored
  ChartAxis x, y;
  LoopDelay delay;
  std::optional<Sampling> sampling;
  int threads = 1;
  SpectrumOptions spectrum;  // clusters are never computed in charts
  ChartMethod method = ChartMethod::Continuation;
  // Only rows j with j % shards == shard are computed (the others keep x, y and no verdict):
  // shard `shard` of `shards` of one chart (app: --shard K/N).
  int shard = 0, shards = 1;
};

struct ChartResult {
  std::vector<ChartCell> cells;  // row-major: y outer, x inner
  int removed_zero_roots = 0;    // roots at 0 (analogue) / multipliers at 1 (digital) set aside
  int continued = 0;             // points certified by continuation (the rest from scratch)
  bool digital = false;
  Characteristic reduced;  // the characteristic function the chart analysed
  const ChartCell& at(int i, int j) const { return cells[static_cast<std::size_t>(j) * x_n + i]; }
  int x_n = 0, y_n = 0;
};

// The names of the gains a chart (or any analysis) treats as active: both axes and every
// fixed gain that is not zero.
std::vector<std::string> activeGains(const Plant& plant, Actuation a, const Gains& fixed,
                                     const std::vector<GainAxis>& axes);

ChartResult stabilityChart(const ChartSpec& spec);

}  // namespace balance::sim
