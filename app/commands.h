#pragma once
// The subcommands of the one balancelab binary. Each adds itself to the root CLI11 app; its
// callback stores the command's exit code.

namespace CLI {
class App;
}

namespace balance::app {

void addSimulateCommand(CLI::App& root, int& exit_code);
// Built with BALANCE_BUILD_UI only (BALANCE_HAVE_UI): off-screen frames, the window.
void addRenderCommand(CLI::App& root, int& exit_code);
void addWindowCommand(CLI::App& root, int& exit_code);
void addExportCommand(CLI::App& root, int& exit_code);
void addPlotCommand(CLI::App& root, int& exit_code);
void addReplayCommand(CLI::App& root, int& exit_code);
void addRunCommand(CLI::App& root, int& exit_code);
void addCheckCommand(CLI::App& root, int& exit_code);
void addAnalyzeCommand(CLI::App& root, int& exit_code);
void addReportCommand(CLI::App& root, int& exit_code);

}  // namespace balance::app
