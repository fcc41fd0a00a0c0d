// balancelab analyze chart: a stability chart over two gains with the others fixed.

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/analyze_commands.h"
#include "app/cli_util.h"
#include "app/figure_options.h"
#include "app/shard_parts.h"
#include "figures/stability_figures.h"
#include "sim/analysis/dcurves.h"
#include "sim/analysis/delay_volume.h"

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
  std::string shard;  // K/N (app/shard_parts.h)
  std::string z;      // delay:LO:HI:N, a delay volume
  std::string delay_tol = "1e-4";
  std::string areas;  // volume: CSV of the stable area per delay
  bool json = false;
  bool no_dcurves = false;
};

// The job's identity for part files: the command and every option that changes the result
// (not --threads, --out, --shard or the pictures).
std::string jobIdentity(const ChartArgs& a) {
  std::string id = "analyze chart" + modelIdentity(a.trial);
  const auto add = [&](const char* name, const std::string& v) {
    if (!v.empty()) id += std::string(" ") + name + "=" + v;
  };
  for (const auto& f : a.fixed) add("--fixed", f);
  add("--x", a.x);
  add("--y", a.y);
  add("--method", a.method);
  add("--z", a.z);
  if (!a.z.empty()) add("--delay-tol", a.delay_tol);
  return id;
}

// Opens --out for the whole file or, with --shard, for a part (its header written).
FILE* openOut(const ChartArgs& a, const Shard& shard, long long units, int per_unit) {
  FILE* f = std::fopen(a.out.c_str(), "w");
  if (f == nullptr) throw UsageError("--out", "cannot write '" + a.out + "'");
  if (shard.given) writePartHeader(f, {jobIdentity(a), units, per_unit}, shard);
  return f;
}

void closeOut(FILE* f, const std::string& path) {
  const bool ok = std::ferror(f) == 0;
  if (std::fclose(f) != 0 || !ok) throw UsageError("--out", "writing '" + path + "' failed");
}

// --z delay:LO:HI:N.
struct DelayAxis {
  double lo = 0.0, hi = 0.0;
  int n = 0;
};

DelayAxis parseDelayAxis(const std::string& text) {
  const auto bad = [&](const std::string& why) {
    return UsageError(
        "--z", "'" + text + "': " + why + "; write delay:LO:HI:N (s), e.g. " + "delay:0.02:0.1:9");
  };
  if (text.rfind("delay:", 0) != 0) throw bad("only the delay can be the third axis");
  std::vector<std::string> f;
  std::string rest = text.substr(6);
  for (std::size_t at; (at = rest.find(':')) != std::string::npos; rest = rest.substr(at + 1))
    f.push_back(rest.substr(0, at));
  f.push_back(rest);
  if (f.size() != 3) throw bad("three fields after delay:");
  DelayAxis d;
  d.lo = parseNumber(f[0], "--z");
  d.hi = parseNumber(f[1], "--z");
  const unsigned long long n = parseCount(f[2], "--z");
  if (n < 1 || n > 1000) throw bad("N must be in 1..1000");
  d.n = static_cast<int>(n);
  if (!(d.lo > 0.0) || !(d.hi >= d.lo) || (d.n > 1 && !(d.hi > d.lo)))
    throw bad("delays must be > 0 and LO < HI (LO = HI with N = 1)");
  return d;
}

int runVolume(const ChartArgs& a, const AnalysisModel& m, const sim::ChartSpec& s,
              const AxisRange& x, const AxisRange& y, const Shard& shard) {
  if (m.sampling) throw UsageError("--z", "a delay volume is of analogue control; drop --sampling");
  const DelayAxis d = parseDelayAxis(a.z);
  if (static_cast<long long>(x.n) * y.n * d.n > 4 * kMaxPoints) {
    throw UsageError("--z", "volume too large: " + std::to_string(1LL * x.n * y.n * d.n) +
                                " points (limit " + std::to_string(4 * kMaxPoints) + ")");
  }
  sim::VolumeSpec v;
  v.chart = s;
  v.lo = d.lo;
  v.hi = d.hi;
  v.n = d.n;
  v.tolerance = parseNumber(a.delay_tol, "--delay-tol");
  if (!(v.tolerance >= 0.0)) throw UsageError("--delay-tol", "must be >= 0 s (0: no bisection)");
  const auto t0 = std::chrono::steady_clock::now();
  const sim::VolumeResult r = sim::delayVolume(v);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!a.out.empty()) {
    FILE* f = openOut(a, shard, y.n, x.n);
    std::fprintf(f, "%s,%s,critical_delay_s,beyond,stable_delays,stable_mask\n",
                 x.gain.name.c_str(), y.gain.name.c_str());
    for (int j = 0; j < y.n; ++j) {
      if (!shard.has(j)) continue;
      for (int i = 0; i < x.n; ++i) {
        const auto& c = r.cells[static_cast<std::size_t>(j) * x.n + i];
        int count = 0;
        for (char ch : c.mask) count += ch == '1';
        if (std::isnan(c.critical)) {
          std::fprintf(f, "%.17g,%.17g,,0,0,%s\n", c.x, c.y, c.mask.c_str());
        } else {
          std::fprintf(f, "%.17g,%.17g,%.17g,%d,%d,%s\n", c.x, c.y, c.critical, c.beyond ? 1 : 0,
                       count, c.mask.c_str());
        }
      }
    }
    closeOut(f, a.out);
  }
  if (!a.areas.empty()) {
    FILE* f = std::fopen(a.areas.c_str(), "w");
    if (f == nullptr) throw UsageError("--areas", "cannot write '" + a.areas + "'");
    std::fprintf(f, "delay_s,stable_points,stable_area\n");
    for (int k = 0; k < d.n; ++k) {
      std::fprintf(f, "%.17g,%d,%.17g\n", r.delays[k], r.stable_points[k], r.stable_area[k]);
    }
    const bool ok = std::ferror(f) == 0;
    if (std::fclose(f) != 0 || !ok) throw UsageError("--areas", "writing '" + a.areas + "' failed");
  }
  if (a.pictures.any()) {
    figures::PictureLabels l;
    l.title = m.label + ": critical delay, " + std::to_string(d.n) + " delays in [" +
              formatNumber(d.lo, 4) + ", " + formatNumber(d.hi, 4) + "] s";
    l.x = axisLabel(*m.plant, m.actuation, x.gain);
    l.y = axisLabel(*m.plant, m.actuation, y.gain);
    a.pictures.write(figures::criticalDelayFigure(r, l));
  }
  nlohmann::ordered_json j;
  j["model"] = m.label;
  j["x"] = {{"gain", x.gain.name}, {"lo", x.lo}, {"hi", x.hi}, {"points", x.n}};
  j["y"] = {{"gain", y.gain.name}, {"lo", y.lo}, {"hi", y.hi}, {"points", y.n}};
  j["delays"] = r.delays;
  j["stable_points"] = r.stable_points;
  j["stable_area"] = r.stable_area;
  double best = 0.0;
  for (const auto& c : r.cells) {
    if (!std::isnan(c.critical)) best = std::max(best, c.critical);
  }
  j["largest_critical_delay"] = best;
  j["continued_points"] = r.continued;
  if (shard.given) j["shard"] = std::to_string(shard.k) + "/" + std::to_string(shard.n);
  if (shard.given) j["shard"] = std::to_string(shard.k) + "/" + std::to_string(shard.n);
  if (!a.out.empty()) j["csv"] = a.out;
  if (!a.areas.empty()) j["areas"] = a.areas;
  a.pictures.describe(j);
  if (a.json) {
    std::cout << j.dump(2) << '\n';
    return 0;
  }
  std::cout << m.label << ": " << x.n << " x " << y.n << " points at " << d.n << " delays ["
            << formatNumber(seconds, 3) << " s on " << s.threads << " thread(s)]\n";
  for (int k = 0; k < d.n; ++k) {
    std::cout << "  delay " << formatNumber(r.delays[k], 6) << " s: " << r.stable_points[k]
              << " stable points, area " << formatNumber(r.stable_area[k], 6) << '\n';
  }
  std::cout << "largest critical delay on the grid: " << formatNumber(best, 6) << " s\n";
  if (!a.out.empty()) std::cout << "critical delays: " << a.out << '\n';
  if (!a.areas.empty()) std::cout << "areas: " << a.areas << '\n';
  a.pictures.print(std::cout);
  return 0;
}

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
  Shard shard;
  if (!a.shard.empty()) {
    shard = parseShard(a.shard);
    if (a.out.empty()) throw UsageError("--shard", "a shard writes a part file: give --out");
    if (a.pictures.any() || !a.areas.empty())
      throw UsageError("--shard", "a shard holds part of the result: draw and sum after merging");
    s.shard = shard.k - 1;
    s.shards = shard.n;
  }
  if (!a.z.empty()) return runVolume(a, m, s, x, y, shard);
  if (!a.areas.empty()) throw UsageError("--areas", "only with --z delay:LO:HI:N");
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
  long long computed = 0;  // the shard's points (all without --shard)
  for (std::size_t k = 0; k < r.cells.size(); ++k) {
    if (!shard.has(static_cast<long long>(k) / x.n)) continue;
    const auto& c = r.cells[k];
    ++computed;
    stable += c.unstable == 0 && !c.on_boundary && c.certified;
    uncertified += !c.certified;
    neutral += c.type == sim::DelayType::Neutral;
    advanced += c.type == sim::DelayType::Advanced;
  }
  if (!a.out.empty()) {
    FILE* f = openOut(a, shard, y.n, x.n);
    std::fprintf(f, "%s,%s,%s,unstable,stable,certified,type,rightmost_re,rightmost_im\n",
                 x.gain.name.c_str(), y.gain.name.c_str(), r.digital ? "radius" : "abscissa");
    for (std::size_t k = 0; k < r.cells.size(); ++k) {
      if (!shard.has(static_cast<long long>(k) / x.n)) continue;
      const auto& c = r.cells[k];
      std::fprintf(f, "%.17g,%.17g,%.17g,%d,%d,%d,%s,%.17g,%.17g\n", c.x, c.y,
                   r.digital ? c.radius : c.abscissa, c.unstable,
                   c.unstable == 0 && !c.on_boundary ? 1 : 0, c.certified ? 1 : 0,
                   r.digital ? "map" : sim::delayTypeName(c.type).c_str(), c.rightmost.real(),
                   c.rightmost.imag());
    }
    closeOut(f, a.out);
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
  j["points"] = computed;
  j["stable_points"] = stable;
  j["uncertified_points"] = uncertified;
  j["neutral_points"] = neutral;
  j["advanced_points"] = advanced;
  j["removed_zero_roots"] = r.removed_zero_roots;
  j["dcurve_branches"] = curves.size();
  j["threads"] = s.threads;
  j["method"] = a.method;
  j["continued_points"] = r.continued;
  if (shard.given) j["shard"] = std::to_string(shard.k) + "/" + std::to_string(shard.n);
  if (!a.out.empty()) j["csv"] = a.out;
  a.pictures.describe(j);
  if (a.json) {
    std::cout << j.dump(2) << '\n';
  } else {
    if (const std::string sl = servoLine(m, true); !sl.empty()) std::cout << sl << '\n';
    std::cout << m.label << ", " << delayDescription(m) << ": " << computed << " points, " << stable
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
  cmd->add_option("--shard", args->shard,
                  "K/N: compute shard K of N (rows j with j mod N = K-1) into a part file "
                  "(--out); join the parts with `analyze merge`");
  cmd->add_option("--z", args->z,
                  "delay:LO:HI:N: a delay volume, the chart at N delays (s); --out then holds "
                  "each point's critical delay");
  cmd->add_option("--delay-tol", args->delay_tol,
                  "volume: bisection tolerance of the critical delay (s; 0 = grid delays only)")
      ->capture_default_str();
  cmd->add_option("--areas", args->areas, "volume: CSV of the stable area at each delay");
  cmd->add_flag("--json", args->json, "print one JSON object");
  cmd->callback([args, &exit_code] { exit_code = runChart(*args); });
}

}  // namespace balance::app
