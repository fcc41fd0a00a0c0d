// balancelab analyze stabilizability: every paper model, stabilizable or not, how, and the
// critical delay (sim/analysis/stabilizability.h).

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/analyze_commands.h"
#include "app/cli_util.h"
#include "app/paper_claims.h"
#include "app/subcommand.h"
#include "sim/analysis/stabilizability.h"

namespace balance::app {

namespace {

struct StabilizabilityArgs {
  std::string threads = "0";
  bool quick = false;
  std::vector<std::string> only;
  bool json = false;
};

int runStabilizability(const StabilizabilityArgs& a) {
  sim::StabilizabilityOptions o;
  o.search.threads = threadCount(static_cast<int>(parseCount(a.threads, "--threads")));
  const std::vector<std::string> known = {
      "1.1.1", "1.1.2", "1.2.1", "1.2.2", "1.3.1", "1.3.2", "1.4.1", "1.4.2", "2.1.1",
      "2.1.2", "2.2.1", "2.2.2", "2.3.1", "2.3.2", "2.4.1", "2.4.2", "stick", "reaction-wheel"};
  for (const auto& m : a.only) {
    if (std::find(known.begin(), known.end(), m) == known.end()) {
      throw UsageError("--only",
                       "unknown row '" + m +
                           "'; accepted: paper 000 codes 1.1.1 .. 2.4.2, stick, reaction-wheel");
    }
  }
  o.only = a.only;
  if (a.quick) {
    // The proofs and closed forms do not depend on the search; the searched rows' "best"
    // values are then upper bounds from a smaller search.
    o.search.random_starts = 2;
    o.search.evaluations = 150;
  }
  const auto rows = sim::stabilizabilityTable(o);
  // Each computed row beside the paper's claim about it (app/paper_claims.h).
  const auto agrees = [](const sim::StabilizabilityRow& r) {
    const auto claim = paperClaim(r.model, r.delay);
    return !claim || agreesWith(r, *claim);
  };
  nlohmann::ordered_json j = nlohmann::ordered_json::array();
  for (const auto& r : rows) {
    nlohmann::ordered_json e;
    e["model"] = r.model;
    e["plant"] = r.plant;
    e["actuation"] = r.actuation;
    e["delay"] = r.delay;
    e["gains"] = r.gains;
    e["type"] = r.type;
    e["stabilizable"] = r.stabilizable;
    e["verdict"] = r.verdict;
    e["tau_crit"] = std::isinf(r.tau_crit) ? nlohmann::ordered_json("inf")
                    : r.tau_crit > 0       ? nlohmann::ordered_json(r.tau_crit)
                                           : nlohmann::ordered_json();
    e["tau"] = r.tau;
    e[r.delay.rfind("digital", 0) == 0 ? "best_spectral_radius" : "best_abscissa"] =
        std::isinf(r.best) ? nlohmann::ordered_json(r.best > 0 ? "inf" : "-inf")
                           : nlohmann::ordered_json(r.best);
    e["best_gains"] = nlohmann::ordered_json::object();
    for (const auto& [n, v] : r.best_gains) e["best_gains"][n] = v;
    e["method"] = sim::methodName(r.method);
    e["detail"] = r.detail;
    e["controllability_rank"] = r.controllability_rank;
    e["state_size"] = r.state_size;
    const auto claim = paperClaim(r.model, r.delay);
    e["paper"] = claim ? std::string(claim->text) : std::string();
    e["agrees_with_paper"] = agrees(r);
    j.push_back(e);
  }
  if (a.json) {
    std::cout << j.dump(2) << '\n';
    return 0;
  }
  std::printf("%-15s %-19s %-13s %-13s %-34s %-12s %s\n", "model", "delay", "actuation",
              "stabilizable", "verdict", "best", "method");
  for (const auto& r : rows) {
    std::printf("%-15s %-19s %-13s %-13s %-34s %-12s %s%s\n", r.model.c_str(), r.delay.c_str(),
                r.actuation.c_str(), r.stabilizable ? "yes" : "no", r.verdict.substr(0, 34).c_str(),
                formatNumber(r.best, 5).c_str(), sim::methodName(r.method).c_str(),
                agrees(r) ? "" : "   <- differs from the paper");
  }
  std::cout << "(best: spectral abscissa in 1/s at the reported delay; spectral radius for "
               "digital; --json for "
               "gains, proofs and the papers' claims)\n";
  return 0;
}

}  // namespace

void addAnalyzeStabilizability(CLI::App& analyze, int& exit_code) {
  auto [cmd, args] = addSubcommand(analyze, exit_code, runStabilizability, "stabilizability",
                                   "Which paper models can be stabilized, how, and up to "
                                   "which delay (about 10 min; --quick: 1 min)");
  cmd->add_option("--threads", args->threads, "threads for the searches (0 = both cores)")
      ->capture_default_str();
  cmd->add_flag("--quick", args->quick,
                "smaller numerical searches (2 random starts, 150 evaluations each): same proofs "
                "and critical delays, "
                "searched rows' best values from less work");
  cmd->add_option("--only", args->only, "only these rows, e.g. 1.4.2,stick (default: all)")
      ->delimiter(',');
  cmd->add_flag("--json", args->json, "print one JSON array");
}

}  // namespace balance::app
