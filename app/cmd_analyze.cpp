// balancelab analyze: the stability-analysis engine (sim/analysis) on the command line.

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <thread>

#include "app/analyze_commands.h"
#include "app/cli_util.h"
#include "app/commands.h"
#include "app/shard_parts.h"
#include "sim/significant.h"

namespace balance::app {

std::string formatNumber(double v, int digits) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return sim::significant(v, digits);
}

int threadCount(int requested) {
  if (requested > 0) return requested;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 2 : static_cast<int>(std::min(hw, 2u));
}

void addAnalyzeCommand(CLI::App& root, int& exit_code) {
  CLI::App* cmd = root.add_subcommand(
      "analyze",
      "Stability analysis: characteristic roots, stability charts, D-curves, critical delays, "
      "stabilizability of every paper model, simulation sweeps, gain design, subject "
      "identification");
  // Not require_subcommand(1): with it, CLI11 reports a misspelt subcommand ('analyze
  // frobnicate') as "A subcommand is required" before it names the stray word; with (0, 1) the
  // stray word is named, and a bare 'analyze' gets the list below.
  cmd->require_subcommand(0, 1);
  cmd->callback([cmd] {
    if (!cmd->get_subcommands().empty()) return;
    std::string names;
    for (const CLI::App* sub : cmd->get_subcommands([](const CLI::App*) { return true; }))
      names += (names.empty() ? "" : ", ") + sub->get_name();
    throw UsageError("name what to analyze: one of " + names + " (see --help)");
  });
  addAnalyzeRoots(*cmd, exit_code);
  addAnalyzeChart(*cmd, exit_code);
  addAnalyzeDCurves(*cmd, exit_code);
  addAnalyzeCriticalDelay(*cmd, exit_code);
  addAnalyzeStabilizability(*cmd, exit_code);
  addAnalyzeSweep(*cmd, exit_code);
  addAnalyzeDesign(*cmd, exit_code);
  addAnalyzeIdentify(*cmd, exit_code);
  addAnalyzeSubject(*cmd, exit_code);
  addAnalyzeMerge(*cmd, exit_code);
}

}  // namespace balance::app
