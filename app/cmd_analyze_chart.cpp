// balancelab analyze chart: a stability chart over two gains with the others fixed.

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/analyze_commands.h"
#include "app/cli_util.h"
#include "app/figure_options.h"
#include "figures/stability_figures.h"
#include "sim/analysis/dcurves.h"

namespace balance::app {

namespace {

constexpr long long kMaxPoints = 4'000'000;  // ~0.5 GB of cells and spectra at most

struct ChartArgs {
  TrialOptions trial;
  std::vector<std::string> fixed;
  std::string x, y;
  std::string out;
  FigureFiles pictures;
  std::string threads = "0";
  std::string method = "continuation";
  bool json = false;
  bool no_dcurves = false;
};

int runChart(const ChartArgs& a) {
  a.pictures.check();
  if (a.method != "continuation" && a.method != "scratch")
    throw UsageError("--method", "'" + a.method + "' is not a method; use continuation or scratch");
  TrialOptions t = a.trial;
  t.gains.insert(t.gains.end(), a.fixed.begin(), a.fixed.end());
  const AnalysisModel m = buildAnalysisModel(t);
  const AxisRange x = parseAxis(m, a.x, "--x", true), y = parseAxis(m, a.y, "--y", true);
  if (x.gain.coordinate == y.gain.coordinate && x.gain.order == y.gain.order) {
    throw UsageError("--y",
                     "the two axes are the same gain (" + x.gain.name + ", " + y.gain.name + ")");
  }
  for (const auto* ax : {&x, &y}) {
    if (sim::gainValue(m.gains, ax->gain) != 0.0) {
      throw UsageError("--fixed", "gain " + ax->gain.name + " is an axis; do not fix it too");
    }
  }
  const long long points = static_cast<long long>(x.n) * y.n;
  if (points > kMaxPoints) {
    throw UsageError("--x/--y", "grid too large: " + std::to_string(points) + " points (limit " +
                                    std::to_string(kMaxPoints) + "); use fewer points");
  }
  sim::ChartSpec s;
  s.ch = m.characteristic;
  s.servo = m.servo;
  s.plant = m.plant.get();
  s.actuation = m.actuation;
  s.fixed = m.gains;
  s.x = {x.gain, x.lo, x.hi, x.n};
  s.y = {y.gain, y.lo, y.hi, y.n};
  s.delay = m.delay;
  s.sampling = m.sampling;
  s.threads = threadCount(static_cast<int>(parseCount(a.threads, "--threads")));
  s.method = a.method == "scratch" ? sim::ChartMethod::Scratch : sim::ChartMethod::Continuation;
  if (!m.sampling) {
    const sim::DelayType type = sim::closedLoop(m.characteristic, m.gains, m.delay).type();
    (void)type;  // each point reports its own type
  }
  const auto t0 = std::chrono::steady_clock::now();
  const sim::ChartResult r = sim::stabilityChart(s);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::vector<sim::DCurve> curves;
  if (!m.sampling && !a.no_dcurves) {
    sim::DCurveSpec d;
    d.ch = r.reduced;
    d.fixed = m.gains;
    d.x = x.gain;
    d.y = y.gain;
    d.delay = m.delay;
    d.window = {x.lo, x.hi, y.lo, y.hi};
    curves = sim::dCurves(d);
  }
  int stable = 0, uncertified = 0, neutral = 0, advanced = 0;
  for (const auto& c : r.cells) {
    stable += c.unstable == 0 && !c.on_boundary && c.certified;
    uncertified += !c.certified;
    neutral += c.type == sim::DelayType::Neutral;
    advanced += c.type == sim::DelayType::Advanced;
  }
  if (!a.out.empty()) {
    FILE* f = std::fopen(a.out.c_str(), "w");
    if (f == nullptr) throw UsageError("--out", "cannot write '" + a.out + "'");
    std::fprintf(f, "%s,%s,%s,unstable,stable,certified,type,rightmost_re,rightmost_im\n",
                 x.gain.name.c_str(), y.gain.name.c_str(), r.digital ? "radius" : "abscissa");
    for (const auto& c : r.cells) {
      std::fprintf(f, "%.17g,%.17g,%.17g,%d,%d,%d,%s,%.17g,%.17g\n", c.x, c.y,
                   r.digital ? c.radius : c.abscissa, c.unstable,
                   c.unstable == 0 && !c.on_boundary ? 1 : 0, c.certified ? 1 : 0,
                   r.digital ? "map" : sim::delayTypeName(c.type).c_str(), c.rightmost.real(),
                   c.rightmost.imag());
    }
    const bool ok = std::ferror(f) == 0;
    if (std::fclose(f) != 0 || !ok) throw UsageError("--out", "writing '" + a.out + "' failed");
  }
  if (a.pictures.any()) {
    figures::PictureLabels l;
    l.title = m.label + ", " + delayDescription(m) + (r.digital ? " (digital)" : "");
    l.x = axisLabel(*m.plant, m.actuation, x.gain);
    l.y = axisLabel(*m.plant, m.actuation, y.gain);
    a.pictures.write(figures::stabilityChartFigure(r, curves, l));
  }
  nlohmann::ordered_json j;
  j["model"] = m.label;
  if (!servoLabel(m, true).empty()) j["servo"] = servoLabel(m, true);
  j["delay"] = delayDescription(m);
  j["control"] = r.digital ? "digital" : "analogue";
  j["x"] = {{"gain", x.gain.name}, {"lo", x.lo}, {"hi", x.hi}, {"points", x.n}};
  j["y"] = {{"gain", y.gain.name}, {"lo", y.lo}, {"hi", y.hi}, {"points", y.n}};
  j["points"] = points;
  j["stable_points"] = stable;
  j["uncertified_points"] = uncertified;
  j["neutral_points"] = neutral;
  j["advanced_points"] = advanced;
  j["removed_zero_roots"] = r.removed_zero_roots;
  j["dcurve_branches"] = curves.size();
  j["threads"] = s.threads;
  j["method"] = a.method;
  j["continued_points"] = r.continued;
  if (!a.out.empty()) j["csv"] = a.out;
  a.pictures.describe(j);
  if (a.json) {
    std::cout << j.dump(2) << '\n';
  } else {
    if (const std::string sl = servoLine(m, true); !sl.empty()) std::cout << sl << '\n';
    std::cout << m.label << ", " << delayDescription(m) << ": " << points << " points, " << stable
              << " stable";
    if (uncertified) std::cout << ", " << uncertified << " not certified";
    if (advanced) std::cout << ", " << advanced << " advanced (infinitely many unstable roots)";
    std::cout << " [" << formatNumber(seconds, 3) << " s on " << s.threads << " thread(s)]\n";
    if (!a.out.empty()) std::cout << "chart: " << a.out << '\n';
    a.pictures.print(std::cout);
  }
  return 0;
}

}  // namespace

void addAnalyzeChart(CLI::App& analyze, int& exit_code) {
  auto args = std::make_shared<ChartArgs>();
  CLI::App* cmd = analyze.add_subcommand("chart",
                                         "Stability chart over two gains (rightmost root / "
                                         "spectral radius and unstable roots per point)");
  addModelOptions(*cmd, args->trial, {});
  cmd->add_option("--x", args->x, "x axis: GAIN:LOW:HIGH:POINTS, e.g. Px:-30:0:200")->required();
  cmd->add_option("--y", args->y, "y axis: GAIN:LOW:HIGH:POINTS")->required();
  cmd->add_option("--fixed", args->fixed,
                  "the other gains, e.g. Ppsi=16,Dpsi=4.4 (same as --gains)");
  cmd->add_option("--out", args->out, "CSV, one row per grid point (long format)");
  args->pictures.addOptions(*cmd);
  cmd->add_option("--threads", args->threads, "threads (0 = both cores)")->capture_default_str();
  cmd->add_flag("--no-dcurves", args->no_dcurves, "do not draw the D-curves");
  cmd->add_option("--method", args->method,
                  "continuation (each row's points from the previous one's roots, certified) or "
                  "scratch (every point from scratch, the reference)")
      ->capture_default_str();
  cmd->add_flag("--json", args->json, "print one JSON object");
  cmd->callback([args, &exit_code] { exit_code = runChart(*args); });
}

}  // namespace balance::app
