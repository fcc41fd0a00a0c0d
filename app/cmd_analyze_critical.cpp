// balancelab analyze critical-delay: the largest delay for which some gain set is stable.

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/analyze_commands.h"
#include "app/cli_util.h"
#include "app/subcommand.h"
#include "sim/analysis/argument_count.h"
#include "sim/analysis/critical_delay.h"
#include "sim/analysis/digital_design.h"
#include "sim/analysis/robustness.h"
#include "sim/trial_budget.h"

namespace balance::app {

namespace {

struct CriticalArgs {
  TrialOptions trial;
  std::string tau_min = "0.001", tau_max = "10";
  std::string threads = "0";
  bool digital = false;
  bool robustness = false;
  bool json = false;
};

// The gains that keep the delayed equation retarded (their term's degree is below P0's).
std::vector<std::string> retardedGains(const AnalysisModel& m, std::vector<std::string>* excluded) {
  std::vector<std::string> out;
  const int n = m.characteristic.P0.degree();
  for (const auto& t : m.characteristic.terms) {
    (t.B.degree() < n ? out : *excluded).push_back(t.gain);
  }
  return out;
}

nlohmann::ordered_json gainsJson(const AnalysisModel& m, const sim::Gains& g,
                                 const std::vector<std::string>& names) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [name, value] : sim::listGains(*m.plant, m.actuation, g)) {
    for (const auto& n : names) {
      if (n == name) j[name] = value;
    }
  }
  return j;
}

std::string gainsText(const nlohmann::ordered_json& j) {
  std::string s;
  for (const auto& [k, v] : j.items())
    s += (s.empty() ? "" : ",") + k + "=" + formatNumber(v.get<double>(), 8);
  return s;
}

int digitalRun(const CriticalArgs& a, const AnalysisModel& m,
               const std::vector<std::string>& names) {
  sim::SearchOptions o;
  o.threads = threadCount(static_cast<int>(parseCount(a.threads, "--threads")));
  const sim::DigitalCritical c = sim::criticalSamplingPeriod(
      *m.plant, m.actuation, names, 1, parseNumber(a.tau_min, "--tau-min"),
      parseNumber(a.tau_max, "--tau-max"), o);
  nlohmann::ordered_json j;
  j["model"] = m.label;
  if (!servoLabel(m, false).empty()) j["servo"] = servoLabel(m, false);
  j["control"] = "digital, sampling period = delay";
  j["found"] = c.found;
  j["tau_crit"] = c.found ? nlohmann::ordered_json(c.period_crit) : nlohmann::ordered_json();
  j["method"] = sim::methodName(c.method);
  j["best_gains_below"] = gainsJson(m, c.below.gains, names);
  j["spectral_radius_below"] = c.below.radius;
  j["note"] = c.note;
  if (a.json) {
    std::cout << j.dump(2) << '\n';
    return 0;
  }
  if (const std::string sl = servoLine(m, false); !sl.empty()) std::cout << sl << '\n';
  std::cout << m.label << ", digital control with the delay equal to the sampling period:\n";
  if (c.found) {
    std::cout << "critical period T = tau = " << formatNumber(c.period_crit, 10) << " s ("
              << sim::methodName(c.method) << ")\n"
              << "best gains at 0.99 T_crit: " << gainsText(j["best_gains_below"])
              << ", spectral radius " << formatNumber(c.below.radius, 8) << '\n';
  }
  std::cout << c.note << '\n';
  return 0;
}

int runCritical(const CriticalArgs& a) {
  TrialOptions t = a.trial;
  if (!t.model.empty() && t.model.size() == 5 && t.model[4] == '1') {
    throw UsageError("--model", "model " + t.model +
                                    " has no delay; critical-delay needs the delayed case " +
                                    t.model.substr(0, 4) + "2");
  }
  if (t.delay != "0")
    throw UsageError("--delay", "critical-delay scans the delay; give --tau-min/--tau-max instead");
  t.delay = "1";  // a placeholder for the model checks; the scan sets tau
  // The scan's cost grows with the delay: the same bound as any trial's (sim/trial_budget.h).
  if (parseNumber(a.tau_max, "--tau-max") > sim::kMaxDelaySeconds) {
    throw UsageError("--tau-max", a.tau_max + " s is longer than the longest delay analysed, " +
                                      formatNumber(sim::kMaxDelaySeconds) + " s");
  }
  const AnalysisModel m = buildAnalysisModel(t);
  std::vector<std::string> excluded;
  const std::vector<std::string> names = retardedGains(m, &excluded);
  if (names.empty()) throw UsageError("--model", "no gain keeps this model retarded");
  if (m.sampling)
    throw UsageError("--sampling",
                     "critical-delay scans the delay; use --digital (T = tau, paper 003)");
  if (a.digital) return digitalRun(a, m, names);
  sim::CriticalDelaySpec s;
  s.kernel = m.delay.kernel;
  s.dead_time = m.delay.dead_time;
  s.tau_min = parseNumber(a.tau_min, "--tau-min");
  s.tau_max = parseNumber(a.tau_max, "--tau-max");
  if (!(s.tau_min > 0) || !(s.tau_max > s.tau_min))
    throw UsageError("--tau-max", "need 0 < tau-min < tau-max");
  s.search.threads = threadCount(static_cast<int>(parseCount(a.threads, "--threads")));
  const sim::Characteristic ch = m.characteristic.reduced(names);
  const sim::CriticalDelay c = sim::criticalDelay(ch, s);
  nlohmann::ordered_json j;
  j["model"] = m.label;
  if (!servoLabel(m).empty()) j["servo"] = servoLabel(m);
  j["kernel"] = sim::formatKernel(m.delay.kernel);
  j["dead_time_s"] = m.delay.dead_time;
  j["gains"] = names;
  j["excluded_gains"] = excluded;
  j["verdict"] = sim::verdictName(c.verdict);
  j["tau_crit"] = c.verdict == sim::DelayVerdict::Critical ? nlohmann::ordered_json(c.tau_crit)
                                                           : nlohmann::ordered_json();
  j["method"] = sim::methodName(c.method);
  const auto best = [&](const sim::BestStability& b) {
    nlohmann::ordered_json o;
    o["tau"] = b.tau;
    o["gains"] = gainsJson(m, b.gains, names);
    o["abscissa"] = b.abscissa;
    o["method"] = sim::methodName(b.method);
    o["multiplicity"] = b.multiplicity;
    o["dominant"] = b.dominant;
    o["unstable_argument_principle"] = b.unstable;
    return o;
  };
  if (c.verdict == sim::DelayVerdict::Critical) {
    j["below"] = best(c.below);
    j["below_margin"] = c.below_margin;
    j["above"] = best(c.above);
  }
  j["scan"] = nlohmann::ordered_json::array();
  for (const auto& p : c.scan)
    j["scan"].push_back({{"tau", p.tau}, {"abscissa", p.abscissa}, {"verified", p.verified}});
  j["note"] = c.note;
  std::vector<std::pair<double, sim::Robustness>> rob;
  if (a.robustness && c.verdict == sim::DelayVerdict::Critical) {
    std::vector<sim::GainAxis> axes;
    for (const auto& n : names) axes.push_back(sim::gainAxis(*m.plant, m.actuation, n));
    j["robustness"] = nlohmann::ordered_json::array();
    for (double f : {0.1, 0.3, 0.5, 0.8, 0.9}) {
      const sim::LoopDelay d{s.kernel, f * c.tau_crit, s.dead_time};
      const sim::BestStability b = sim::bestStability(ch, d, s.search);
      const sim::Robustness r = sim::gainRobustness(
          b.gains, axes,
          [&](const sim::Gains& g) {
            const sim::ArgumentCount n = sim::countRootsRightOf(sim::closedLoop(ch, g, d));
            return n.valid && !n.on_line && n.right == 0;
          },
          16, 1);
      nlohmann::ordered_json o;
      o["tau_fraction"] = f;
      o["tau"] = f * c.tau_crit;
      o["abscissa"] = b.abscissa;
      o["stable_in_double_precision"] = r.stable;
      o["min_relative_radius"] = r.min_radius;
      o["median_relative_radius"] = r.median_radius;
      o["per_gain"] = nlohmann::ordered_json::array();
      for (const auto& pg : r.per_gain)
        o["per_gain"].push_back(
            {{"gain", pg.gain}, {"value", pg.value}, {"lo", pg.lo}, {"hi", pg.hi}});
      j["robustness"].push_back(o);
      rob.emplace_back(f, r);
    }
  }
  if (a.json) {
    std::cout << j.dump(2) << '\n';
    return 0;
  }
  if (const std::string sl = servoLine(m, true); !sl.empty()) std::cout << sl << '\n';
  std::cout << m.label << " (" << sim::formatKernel(m.delay.kernel) << " delay), gains ";
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  std::cout << list << ":\n";
  if (!excluded.empty()) {
    std::string ex;
    for (const auto& n : excluded) ex += (ex.empty() ? "" : ", ") + n;
    std::cout << "  (" << ex << " left at 0: they make the equation neutral or advanced)\n";
  }
  if (c.verdict == sim::DelayVerdict::Critical) {
    std::cout << "tau_crit = " << formatNumber(c.tau_crit, 10) << " s ("
              << sim::methodName(c.method) << ")\n";
    std::cout << "best gains at tau = " << formatNumber(c.below.tau, 6)
              << " s: " << gainsText(j["below"]["gains"]) << "\n  rightmost root "
              << formatNumber(c.below.abscissa, 8) << " 1/s"
              << (c.below.multiplicity ? " (" + std::to_string(c.below.multiplicity) + "-fold)"
                                       : std::string())
              << ", unstable roots by the argument principle: " << c.below.unstable << '\n';
    std::cout << "at tau = " << formatNumber(c.above.tau, 6) << " s the best found is "
              << formatNumber(c.above.abscissa, 6) << " 1/s (unstable)\n";
  } else {
    std::cout << sim::verdictName(c.verdict) << '\n';
  }
  std::cout << c.note << '\n';
  for (const auto& [f, r] : rob) {
    std::cout << "  at " << f << " tau_crit: ";
    if (!r.stable) {
      std::cout << "the optimal gains are not stable in double precision\n";
      continue;
    }
    std::cout << "smallest destabilizing relative change " << formatNumber(r.min_radius, 3)
              << "; per gain:";
    for (const auto& pg : r.per_gain)
      std::cout << ' ' << pg.gain << " [" << formatNumber(pg.lo, 2) << ", "
                << formatNumber(pg.hi, 2) << "]";
    std::cout << '\n';
  }
  return 0;
}

}  // namespace

void addAnalyzeCriticalDelay(CLI::App& analyze, int& exit_code) {
  auto [cmd, args] = addSubcommand(
      analyze, exit_code, runCritical, "critical-delay",
      "The largest delay for which some gain set is stable (best gains, bisected on tau)");
  addModelOptions(*cmd, args->trial, {false, true, false});
  cmd->add_option("--tau-min", args->tau_min, "scan from (s)")->capture_default_str();
  cmd->add_option("--tau-max", args->tau_max, "scan to (s)")->capture_default_str();
  cmd->add_flag("--digital", args->digital,
                "digital control with the sampling period equal to the delay (paper 003)");
  cmd->add_flag(
      "--robustness", args->robustness,
      "also measure how thin the stable set is around the best gains at 0.1 .. 0.9 tau_crit");
  cmd->add_option("--threads", args->threads, "threads for the searches (0 = both cores)")
      ->capture_default_str();
  cmd->add_flag("--json", args->json, "print one JSON object");
}

}  // namespace balance::app
