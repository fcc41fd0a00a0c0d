// balancelab analyze sweep: simulate every point of a gain grid under digital control with
// quantization and saturation of the mv, and classify it (paper 003 sec. 4, Fig. 8).

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "app/analyze_commands.h"
#include "app/cli_util.h"
#include "app/figure_options.h"
#include "app/shard_parts.h"
#include "figures/stability_figures.h"
#include "sim/actuation.h"
#include "sim/analysis/sweep.h"

namespace balance::app {

namespace {

constexpr long long kMaxPoints = 4'000'000;

struct SweepArgs {
  TrialOptions trial;
  std::vector<std::string> fixed;
  std::string x, y, out;
  FigureFiles pictures;
  std::string threads = "0";
  std::string transient_after = "10";
  std::string shard;  // K/N (app/shard_parts.h)
  bool json = false;
};

int runSweep(const SweepArgs& a) {
  a.pictures.check();
  TrialOptions t = a.trial;
  t.gains.insert(t.gains.end(), a.fixed.begin(), a.fixed.end());
  if (t.duration == "20") t.duration = "90";  // paper 003: up to 90 s
  const bool default_init = t.init.empty();
  const AnalysisModel m = buildAnalysisModel(t);
  if (!m.sampling)
    throw UsageError("--sampling", "a sweep simulates digital control: give --sampling (s)");
  const AxisRange x = parseAxis(m, a.x, "--x", true), y = parseAxis(m, a.y, "--y", true);
  if (x.gain.coordinate == y.gain.coordinate && x.gain.order == y.gain.order) {
    throw UsageError("--y", "the two axes are the same gain");
  }
  const long long points = static_cast<long long>(x.n) * y.n;
  if (points > kMaxPoints) {
    throw UsageError("--x/--y", "grid too large: " + std::to_string(points) + " points (limit " +
                                    std::to_string(kMaxPoints) + ")");
  }
  sim::SweepSpec s;
  s.plant = m.plant.get();
  s.actuation = m.actuation;
  s.fixed = m.gains;
  s.x = {x.gain, x.lo, x.hi, x.n};
  s.y = {y.gain, y.lo, y.hi, y.n};
  s.threads = threadCount(static_cast<int>(parseCount(a.threads, "--threads")));
  s.run.period = m.sampling->period;
  s.run.delay_steps = m.sampling->delay_steps;
  s.run.quantum = m.config.actuator.quantum;
  s.run.saturation = m.config.actuator.saturation;
  s.run.duration = m.config.duration;
  s.run.transient_after = parseNumber(a.transient_after, "--transient-after");
  s.run.initial = sim::namedState(*m.plant, m.config.initial);
  if (default_init) {
    const int i =
        m.plant->stateIndex("phi") >= 0 ? m.plant->stateIndex("phi") : m.plant->stateIndex("x");
    s.run.initial[i] = 0.01;
  }
  if (s.run.initial.cwiseAbs().maxCoeff() == 0.0)
    throw UsageError("--init", "the initial state is at rest: nothing to classify");
  Shard shard;
  if (!a.shard.empty()) {
    shard = parseShard(a.shard);
    if (a.out.empty()) throw UsageError("--shard", "a shard writes a part file: give --out");
    if (a.pictures.any())
      throw UsageError("--shard", "a shard holds part of the result: draw after merging");
    s.shard = shard.k - 1;
    s.shards = shard.n;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const sim::SweepResult r = sim::sweep(s);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::map<std::string, int> counts;
  int linear_stable = 0, survive_unstable = 0, fall_stable = 0;
  for (std::size_t k = 0; k < r.cells.size(); ++k) {
    if (!shard.has(static_cast<long long>(k) / x.n)) continue;
    const auto& c = r.cells[k];
    counts[sim::sweepClassName(c.cls)]++;
    const bool ls = c.radius < 1.0;
    const bool survived = c.cls == sim::SweepClass::Rest || c.cls == sim::SweepClass::Bounded;
    linear_stable += ls;
    survive_unstable += survived && !ls;
    fall_stable += !survived && ls;
  }
  if (!a.out.empty()) {
    FILE* f = std::fopen(a.out.c_str(), "w");
    if (f == nullptr) throw UsageError("--out", "cannot write '" + a.out + "'");
    if (shard.given) {
      std::string id = "analyze sweep" + modelIdentity(a.trial);
      for (const auto& g : a.fixed) id += " --fixed=" + g;
      id += " --x=" + a.x + " --y=" + a.y + " --transient-after=" + a.transient_after;
      writePartHeader(f, {id, y.n, x.n}, shard);
    }
    std::fprintf(f, "%s,%s,class,fall_time_s,linear_fall_time_s,final_amplitude,linear_radius\n",
                 x.gain.name.c_str(), y.gain.name.c_str());
    for (std::size_t k = 0; k < r.cells.size(); ++k) {
      if (!shard.has(static_cast<long long>(k) / x.n)) continue;
      const auto& c = r.cells[k];
      std::fprintf(f, "%.17g,%.17g,%s,%.17g,%.17g,%.17g,%.17g\n", c.x, c.y,
                   sim::sweepClassName(c.cls).c_str(), c.fall_time, c.linear_fall_time,
                   c.final_amplitude, c.radius);
    }
    const bool ok = std::ferror(f) == 0;
    if (std::fclose(f) != 0 || !ok) throw UsageError("--out", "writing '" + a.out + "' failed");
  }
  if (a.pictures.any()) {
    figures::PictureLabels l;
    // The quantum and the saturation in the mv's unit: a number without it (0.000537) was
    // read as N mm beside the paper's 0.537 N mm.
    const std::string unit = " " + sim::manipulatedUnit(m.plant->kind(), m.actuation);
    l.title = m.label + ", T = " + formatNumber(m.sampling->period, 4) +
              " s, Q_qs = " + formatNumber(s.run.quantum, 4) + unit +
              ", Q_max = " + formatNumber(s.run.saturation, 4) + unit + ", " +
              formatNumber(s.run.duration, 4) + " s";
    l.x = axisLabel(*m.plant, m.actuation, x.gain);
    l.y = axisLabel(*m.plant, m.actuation, y.gain);
    a.pictures.write(figures::sweepFigure(r, l));
  }
  nlohmann::ordered_json j;
  j["model"] = m.label;
  if (!servoLabel(m, false).empty()) j["servo"] = servoLabel(m, false);
  j["sampling_period_s"] = m.sampling->period;
  j["delay_periods"] = m.sampling->delay_steps;
  j["quantum"] = s.run.quantum;
  j["saturation"] = std::isinf(s.run.saturation) ? nlohmann::ordered_json()
                                                 : nlohmann::ordered_json(s.run.saturation);
  j["duration_s"] = s.run.duration;
  j["points"] = shard.given
                    ? counts["rest"] + counts["bounded"] + counts["transient"] + counts["falls"]
                    : points;
  if (shard.given) j["shard"] = std::to_string(shard.k) + "/" + std::to_string(shard.n);
  for (const char* k : {"rest", "bounded", "transient", "falls"}) j[k] = counts[k];
  j["linear_stable"] = linear_stable;
  j["survive_but_linearly_unstable"] = survive_unstable;
  j["fall_but_linearly_stable"] = fall_stable;
  j["threads"] = s.threads;
  if (!a.out.empty()) j["csv"] = a.out;
  a.pictures.describe(j);
  if (a.json) {
    std::cout << j.dump(2) << '\n';
    return 0;
  }
  if (const std::string sl = servoLine(m, false); !sl.empty()) std::cout << sl << '\n';
  std::cout << m.label << ": " << points << " points x " << s.run.duration << " s: rest "
            << counts["rest"] << ", bounded " << counts["bounded"] << ", transient "
            << counts["transient"] << ", falls " << counts["falls"] << "; linearly stable "
            << linear_stable << ", survive although linearly unstable " << survive_unstable
            << ", fall although linearly stable " << fall_stable << " [" << formatNumber(seconds, 3)
            << " s on " << s.threads << " thread(s)]\n";
  if (!a.out.empty()) std::cout << "sweep: " << a.out << '\n';
  a.pictures.print(std::cout);
  return 0;
}

}  // namespace

void addAnalyzeSweep(CLI::App& analyze, int& exit_code) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* cmd = analyze.add_subcommand("sweep",
                                         "Simulate a gain grid under digital control with "
                                         "quantization/saturation and classify each point");
  addModelOptions(*cmd, args->trial, {true, true, true});
  cmd->add_option("--x", args->x, "x axis: GAIN:LOW:HIGH:POINTS")->required();
  cmd->add_option("--y", args->y, "y axis: GAIN:LOW:HIGH:POINTS")->required();
  cmd->add_option("--fixed", args->fixed, "the other gains (same as --gains)");
  cmd->add_option("--transient-after", args->transient_after,
                  "a fall after this time (s), later than the linear loop explains, is transient "
                  "stabilization")
      ->capture_default_str();
  cmd->add_option("--out", args->out, "CSV, one row per grid point");
  args->pictures.addOptions(*cmd);
  cmd->add_option("--threads", args->threads, "threads (0 = both cores)")->capture_default_str();
  cmd->add_option("--shard", args->shard,
                  "K/N: simulate shard K of N (rows j with j mod N = K-1) into a part file "
                  "(--out); join the parts with `analyze merge`");
  cmd->add_flag("--json", args->json, "print one JSON object");
  cmd->callback([args, &exit_code] { exit_code = runSweep(*args); });
}

}  // namespace balance::app
