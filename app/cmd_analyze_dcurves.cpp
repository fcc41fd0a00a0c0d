// balancelab analyze dcurves: the D-curves (D-subdivision) of two gains.

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/analyze_commands.h"
#include "app/cli_util.h"
#include "app/subcommand.h"
#include "sim/analysis/dcurves.h"

namespace balance::app {

namespace {

struct DCurvesArgs {
  TrialOptions trial;
  std::vector<std::string> fixed;
  std::string x, y;
  std::string omega_max = "0";
  std::string samples = "4000";
  std::string out;
  bool json = false;
};

int runDCurves(const DCurvesArgs& a) {
  TrialOptions t = a.trial;
  t.gains.insert(t.gains.end(), a.fixed.begin(), a.fixed.end());
  const AnalysisModel m = buildAnalysisModel(t);
  if (m.sampling)
    throw UsageError("--sampling",
                     "D-curves are for analogue control; chart the digital map instead");
  const AxisRange x = parseAxis(m, a.x, "--x", false), y = parseAxis(m, a.y, "--y", false);
  if (x.gain.coordinate == y.gain.coordinate && x.gain.order == y.gain.order) {
    throw UsageError("--y", "the two axes are the same gain");
  }
  sim::DCurveSpec s;
  s.ch = m.characteristic.reduced(activeGainNames(m, m.gains, {x.gain, y.gain}));
  s.fixed = m.gains;
  s.x = x.gain;
  s.y = y.gain;
  s.delay = m.delay;
  s.samples = static_cast<int>(parseCount(a.samples, "--samples"));
  s.omega_max = parseNumber(a.omega_max, "--omega-max");
  if (s.omega_max < 0) throw UsageError("--omega-max", "must be >= 0 rad/s (0 = automatic)");
  const bool window = x.hi > x.lo && y.hi > y.lo;
  if ((x.hi > x.lo) != (y.hi > y.lo))
    throw UsageError("--y", "give a range for both axes or for neither");
  if (window) {
    s.window = {x.lo, x.hi, y.lo, y.hi};
  } else {
    // No window: frequencies up to two delay periods (or ten times the plant's fastest root),
    // and a window that holds them.
    if (s.omega_max == 0.0) {
      const double h = m.delay.tau + m.delay.dead_time;
      double fastest = 1.0;
      for (const auto& z : s.ch.P0.roots()) fastest = std::max(fastest, std::abs(z));
      s.omega_max = h > 0 ? 4 * M_PI / h : 10 * fastest;
    }
    s.window = {-1e300, 1e300, -1e300, 1e300};
    const auto wide = sim::dCurves(s);
    double xl = 1e300, xh = -1e300, yl = 1e300, yh = -1e300;
    for (const auto& c : wide) {
      if (c.zero_frequency) continue;
      for (const auto& p : c.points) {
        xl = std::min(xl, p.x);
        xh = std::max(xh, p.x);
        yl = std::min(yl, p.y);
        yh = std::max(yh, p.y);
      }
    }
    if (!(xh > xl) || !(yh > yl))
      throw UsageError("--x/--y", "no D-curve in this frequency range; give ranges");
    s.window = {xl, xh, yl, yh};
  }
  const auto curves = sim::dCurves(s);
  if (!a.out.empty()) {
    FILE* f = std::fopen(a.out.c_str(), "w");
    if (f == nullptr) throw UsageError("--out", "cannot write '" + a.out + "'");
    std::fprintf(f, "branch,zero_frequency,omega_rad_s,%s,%s\n", x.gain.name.c_str(),
                 y.gain.name.c_str());
    for (std::size_t b = 0; b < curves.size(); ++b) {
      for (const auto& p : curves[b].points) {
        // Points are in physical units internally only through the axis scale: output in axis
        // units.
        std::fprintf(f, "%zu,%d,%.17g,%.17g,%.17g\n", b, curves[b].zero_frequency ? 1 : 0, p.omega,
                     p.x, p.y);
      }
    }
    const bool ok = std::ferror(f) == 0;
    if (std::fclose(f) != 0 || !ok) throw UsageError("--out", "writing '" + a.out + "' failed");
  }
  nlohmann::ordered_json j;
  j["model"] = m.label;
  if (!servoLabel(m, true).empty()) j["servo"] = servoLabel(m, true);
  j["delay"] = delayDescription(m);
  j["x"] = x.gain.name;
  j["y"] = y.gain.name;
  j["window"] = {s.window.x_lo, s.window.x_hi, s.window.y_lo, s.window.y_hi};
  j["omega_max"] = s.omega_max > 0 ? s.omega_max : sim::crossingFrequencyBound(s);
  j["branches"] = nlohmann::ordered_json::array();
  for (const auto& c : curves) {
    j["branches"].push_back({{"zero_frequency", c.zero_frequency},
                             {"points", c.points.size()},
                             {"omega_from", c.points.empty() ? 0.0 : c.points.front().omega},
                             {"omega_to", c.points.empty() ? 0.0 : c.points.back().omega}});
  }
  if (!a.out.empty()) j["csv"] = a.out;
  if (a.json) {
    std::cout << j.dump(2) << '\n';
    return 0;
  }
  if (const std::string sl = servoLine(m, true); !sl.empty()) std::cout << sl << '\n';
  std::cout << m.label << ", " << delayDescription(m) << ": " << curves.size()
            << " D-curve branch(es) in " << x.gain.name << " [" << formatNumber(s.window.x_lo)
            << ", " << formatNumber(s.window.x_hi) << "] x " << y.gain.name << " ["
            << formatNumber(s.window.y_lo) << ", " << formatNumber(s.window.y_hi) << "]\n";
  for (const auto& c : curves) {
    if (c.zero_frequency) {
      std::cout << "  omega = 0 (a root at lambda = 0): a line\n";
    } else if (!c.points.empty()) {
      std::cout << "  omega " << formatNumber(c.points.front().omega) << " .. "
                << formatNumber(c.points.back().omega) << " rad/s, " << c.points.size()
                << " points\n";
    }
  }
  if (!a.out.empty()) std::cout << "curves: " << a.out << '\n';
  return 0;
}

}  // namespace

void addAnalyzeDCurves(CLI::App& analyze, int& exit_code) {
  auto [cmd, args] =
      addSubcommand(analyze, exit_code, runDCurves, "dcurves",
                    "D-curves: where a root crosses the imaginary axis, in two gains");
  addModelOptions(*cmd, args->trial, {true, false, false});
  cmd->add_option("--x", args->x, "x gain, optionally with a window: GAIN[:LOW:HIGH]")->required();
  cmd->add_option("--y", args->y, "y gain, optionally with a window: GAIN[:LOW:HIGH]")->required();
  cmd->add_option("--fixed", args->fixed, "the other gains (same as --gains)");
  cmd->add_option("--omega-max", args->omega_max, "highest frequency (rad/s; 0 = automatic)")
      ->capture_default_str();
  cmd->add_option("--samples", args->samples, "initial frequency samples (refined where needed)")
      ->capture_default_str();
  cmd->add_option("--out", args->out, "CSV: branch, zero_frequency, omega, x, y");
  cmd->add_flag("--json", args->json, "print one JSON object");
}

}  // namespace balance::app
