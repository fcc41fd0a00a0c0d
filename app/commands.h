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

}  // namespace balance::app
