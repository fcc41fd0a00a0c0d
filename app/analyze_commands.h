#pragma once
// The subcommands of `balancelab analyze`, one file each (app/cmd_analyze_<name>.cpp); they
// add themselves to the `analyze` command (app/cmd_analyze.cpp).

#include <string>

#include "app/analysis_options.h"

namespace CLI {
class App;
}

namespace balance::app {

void addAnalyzeRoots(CLI::App& analyze, int& exit_code);
void addAnalyzeChart(CLI::App& analyze, int& exit_code);
void addAnalyzeDCurves(CLI::App& analyze, int& exit_code);
void addAnalyzeCriticalDelay(CLI::App& analyze, int& exit_code);
void addAnalyzeStabilizability(CLI::App& analyze, int& exit_code);
void addAnalyzeSweep(CLI::App& analyze, int& exit_code);
void addAnalyzeDesign(CLI::App& analyze, int& exit_code);
void addAnalyzeIdentify(CLI::App& analyze, int& exit_code);
void addAnalyzeSubject(CLI::App& analyze, int& exit_code);

// Shared output helpers.
std::string formatNumber(double v, int digits = 6);
// --threads: 0 means both cores (std::thread::hardware_concurrency, at most 2 here).
int threadCount(int requested);

}  // namespace balance::app
