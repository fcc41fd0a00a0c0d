// balancelab analyze design: model-subject gains from theory (a real root of maximal
// multiplicity, or a multiple root placed at a chosen s), verified by counting roots.

#include <CLI/CLI.hpp>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/analyze_commands.h"
#include "app/cli_util.h"
#include "app/subcommand.h"
#include "sim/analysis/argument_count.h"
#include "sim/analysis/best_gains.h"
#include "sim/analysis/digital_design.h"
#include "sim/analysis/multiple_root.h"
#include "sim/analysis/spectrum.h"

namespace balance::app {

namespace {

struct DesignArgs {
  TrialOptions trial;
  std::string root;
  bool json = false;
};

int runDesign(const DesignArgs& a) {
  const AnalysisModel m = buildAnalysisModel(a.trial);
  std::vector<std::string> names;
  const int n = m.characteristic.P0.degree();
  for (const auto& t : m.characteristic.terms) {
    if (t.B.degree() < n) names.push_back(t.gain);
  }
  nlohmann::ordered_json j;
  j["model"] = m.label;
  if (!servoLabel(m, !m.sampling).empty()) j["servo"] = servoLabel(m, !m.sampling);
  j["delay"] = delayDescription(m);
  sim::Gains gains;
  if (m.sampling) {
    if (!a.root.empty()) throw UsageError("--root", "not available under digital control");
    sim::SearchOptions o;
    const sim::DigitalBest b = sim::bestDigital(*m.plant, m.actuation, names, *m.sampling, o);
    gains = b.gains;
    j["method"] = sim::methodName(b.method);
    j["spectral_radius"] = b.radius;
    j["bound"] = b.bound;
    j["proven_optimal"] = b.proven;
    j["stable"] = b.radius < 1.0;
  } else {
    const sim::Characteristic ch = m.characteristic.reduced(names);
    const std::string obstacle = sim::multipleRootObstacle(ch);
    if (!obstacle.empty()) throw UsageError("--model", "no multiple-root design: " + obstacle);
    std::optional<sim::MultipleRootDesign> d;
    if (a.root.empty()) {
      d = sim::maximalMultiplicityDesign(ch, m.delay);
    } else {
      d = sim::multipleRootDesignAt(ch, m.delay, parseNumber(a.root, "--root"));
    }
    if (!d) throw UsageError("--delay", "no real multiple root exists at this delay");
    gains = d->gains;
    const sim::QuasiPolynomial f = sim::closedLoop(ch, gains, m.delay);
    const sim::Spectrum sp = sim::rightmostRoots(f);
    const sim::ArgumentCount c = sim::countRootsRightOf(f, 0.0);
    j["method"] = a.root.empty() ? sim::methodName(sim::Method::MaximalMultiplicity)
                                 : std::string("placed multiple root");
    j["root"] = d->s;
    j["multiplicity"] = d->multiplicity;
    j["dominant"] = a.root.empty() ? sim::designIsDominant(ch, m.delay, *d)
                                   : (sp.abscissa <= d->s + 1e-2 * (1 + std::abs(d->s)));
    j["rightmost_root_re"] = sp.abscissa;
    j["unstable_argument_principle"] = c.valid && !c.on_line ? c.right : -1;
    j["stable"] = c.valid && !c.on_line && c.right == 0;
  }
  std::string list;
  j["gains"] = nlohmann::ordered_json::object();
  for (const auto& [name, value] : sim::listGains(*m.plant, m.actuation, gains)) {
    for (const auto& nm : names) {
      if (nm != name) continue;
      j["gains"][name] = value;
      list += (list.empty() ? "" : ",") + name + "=" + formatNumber(value, 10);
    }
  }
  j["gains_option"] = "--gains " + list;
  if (a.json) {
    std::cout << j.dump(2) << '\n';
    return 0;
  }
  if (const std::string sl = servoLine(m, !m.sampling); !sl.empty()) std::cout << sl << '\n';
  std::cout << m.label << ", " << delayDescription(m) << " (" << j["method"].get<std::string>()
            << "):\n  --gains " << list << '\n';
  if (m.sampling) {
    std::cout << "  spectral radius " << formatNumber(j["spectral_radius"].get<double>(), 8)
              << (j["proven_optimal"].get<bool>() ? " (the Gauss-Lucas optimum)" : "") << '\n';
  } else {
    std::cout << "  " << j["multiplicity"].get<int>() << "-fold root at "
              << formatNumber(j["root"].get<double>(), 10) << " 1/s; "
              << (j["dominant"].get<bool>() ? "it is the rightmost root" : "NOT the rightmost root")
              << "; unstable roots (argument principle): "
              << j["unstable_argument_principle"].get<int>() << '\n';
  }
  return 0;
}

}  // namespace

void addAnalyzeDesign(CLI::App& analyze, int& exit_code) {
  auto [cmd, args] = addSubcommand(analyze, exit_code, runDesign, "design",
                                   "Gains from theory: the root of maximal multiplicity "
                                   "(fastest decay), or a multiple root at --root");
  addModelOptions(*cmd, args->trial, {false, true, false});
  cmd->add_option("--root", args->root, "place a multiple root here instead (1/s, e.g. -2)");
  cmd->add_flag("--json", args->json, "print one JSON object");
}

}  // namespace balance::app
