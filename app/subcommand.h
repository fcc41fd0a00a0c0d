#pragma once
// A subcommand as every command declares it: its options fill an Args that lives as long as
// the CLI11 app (the callback holds it), and its callback stores run(args)'s exit code. The
// CLI11 wiring written once, so a command's file declares only its options.

#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <utility>

namespace balance::app {

template <class Args>
struct Subcommand {
  CLI::App* cmd;
  std::shared_ptr<Args> args;
};

// `parent`'s subcommand `name`; on its callback, exit_code = run(*args).
template <class Args>
Subcommand<Args> addSubcommand(CLI::App& parent, int& exit_code, int (*run)(const Args&),
                               std::string name, std::string description) {
  auto args = std::make_shared<Args>();
  CLI::App* cmd = parent.add_subcommand(std::move(name), std::move(description));
  cmd->callback([args, run, &exit_code] { exit_code = run(*args); });
  return {cmd, args};
}

// The database every reading command takes first: the positional DB, required.
inline void addDatabaseArgument(CLI::App& cmd, std::string& db) {
  cmd.add_option("DB", db, "the database")->required();
}

}  // namespace balance::app
