// balancelab: one binary, subcommands (see README.md, "Command line").

#include <CLI/CLI.hpp>
#include <iostream>
#include <new>

#include "app/cli_util.h"
#include "app/commands.h"
#include "app/resource_paths.h"
#include "app/stop_signals.h"
#include "app/version.h"
#include "app/windowed_run.h"
#include "data/atomic_file.h"
#include "data/database_error.h"
#include "sim/spec_error.h"
#ifdef BALANCE_HAVE_UI
#include "app/launcher.h"
#endif

int main(int argc, char** argv) {
  using namespace balance::app;
  setUpProcessSignals();
  CLI::App app{"balancelab " + std::string(kVersion) +
               ": human balancing experiments (ball and pendulum-cart on a see-saw, stick on a "
               "cart, reaction-wheel pendulum) with imposed feedback delays"};
  // What sessions record (app/session_provenance.cpp), and where the bundled files are found.
  app.set_version_flag("--version", [] {
    const ResourceDir p = findResourceDir(Resource::Protocols);
    return "balancelab " + std::string(kVersion) + " (git " + kGitRevision +
           ")\nbundled protocols: " +
           (p.found() ? p.path.string() + " (" + p.origin + ")" : p.origin);
  });
  app.require_subcommand(0, 1);
  int exit_code = 0;
  addSimulateCommand(app, exit_code);
#ifdef BALANCE_HAVE_UI
  // The GUI commands; `run` (added below) gets --window and --frames (app/windowed_run.h).
  addRenderCommand(app, exit_code);
  addWindowCommand(app, exit_code);
  useWindowedRun(&uiWindowedRun());
#endif
  addExportCommand(app, exit_code);
  addPlotCommand(app, exit_code);
  addReplayCommand(app, exit_code);
  addRunCommand(app, exit_code);
  addCheckCommand(app, exit_code);
  addAnalyzeCommand(app, exit_code);
  addReportCommand(app, exit_code);
#ifdef BALANCE_HAVE_UI
  // No subcommand: the experimenter's set-up screen (app/launcher.h).
  const auto launcher = addLauncher(app);
#endif

  const auto command = [&] {
    const auto subs = app.get_subcommands();
    return subs.empty() ? std::string("balancelab") : "balancelab " + subs.front()->get_name();
  };
  // Every error is one line (cut if a value quoted in it is huge) and an exit code; nothing
  // escapes as an uncaught exception (abort, core dump).
  const auto fail = [&](const std::string& message, int code) {
    std::cerr << cutMessage(command() + ": " + message) << '\n';
    return code;
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(std::string(e.what()) + " (see --help)", kExitUsage);
  } catch (const UsageError& e) {
    return fail(e.what(), kExitUsage);
  } catch (const balance::sim::SpecError& e) {
    return fail(e.what(), kExitUsage);
  } catch (const balance::data::DatabaseError& e) {
    return fail(e.what(), kExitData);
  } catch (const balance::data::ExportError& e) {
    return fail(e.what(), kExitData);
  } catch (const std::bad_alloc&) {
    return fail("out of memory: the request needs more memory than this computer gives it",
                kExitData);
  } catch (const std::exception& e) {
    return fail(std::string("internal error: ") + e.what() + " (please report it)", 1);
  }
  if (app.get_subcommands().empty()) {
#ifdef BALANCE_HAVE_UI
    return launcher();
#else
    std::cout << app.help();
    return 0;
#endif
  }
  return exit_code;
}
