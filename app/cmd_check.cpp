// balancelab check FILE...: validate protocol files before a subject sits down. Every
// problem of every file is printed as file:line:column: message (stderr); exit code 2 if any
// file has one.

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli_util.h"
#include "app/commands.h"
#include "app/subcommand.h"
#include "protocols/protocol_parser.h"
#include "protocols/trial_keys.h"

namespace balance::app {

namespace {

struct ProtocolCheckArgs {
  std::vector<std::string> files;
  bool json = false;
  bool keys_markdown = false;
};

// What a valid protocol amounts to: trials scheduled, and the longest a session can take
// (every trial to its full duration; a staircase to its max_trials, if it has one; a
// reaction trial to its longest foreperiod and response window, without the repeats of
// invalid trials, which have no bound).
struct Extent {
  int trials = 0;
  int staircase_blocks = 0;
  bool bounded = true;  // false when a staircase stops on reversals only
  double longest_s = 0.0;
};

Extent extentOf(const protocols::Protocol& p) {
  Extent e;
  for (std::size_t i = 0; i < p.blocks.size(); ++i) {
    const auto& b = p.blocks[i];
    const auto trialLength = [&b](const protocols::TrialSpec& s) {
      // A reaction trial runs its longest foreperiod and response window, not the physics.
      const double running =
          b.reaction ? b.reaction->foreperiod.max + b.reaction->miss : s.config.duration;
      const double feedback = b.reaction && !b.reaction->feedback ? 0.0 : s.timing.feedback;
      return s.timing.countdown + running + feedback + s.timing.rest;
    };
    if (b.staircase) {
      ++e.staircase_blocks;
      if (b.staircase->max_trials > 0) {
        e.longest_s += b.staircase->max_trials * trialLength(b.conditions.front().spec);
      } else {
        e.bounded = false;
      }
    } else {
      for (const auto& c : b.conditions) e.longest_s += b.repetitions * trialLength(c.spec);
      e.trials += b.repetitions * static_cast<int>(b.conditions.size());
    }
    if (i + 1 < p.blocks.size()) e.longest_s += b.break_s;
  }
  return e;
}

std::string minutes(double s) {
  std::ostringstream o;
  o.precision(3);
  o << s / 60.0 << " min";
  return o.str();
}

int runProtocolCheck(const ProtocolCheckArgs& a) {
  if (a.keys_markdown) {
    if (!a.files.empty()) throw UsageError("--keys-markdown", "takes no protocol file");
    std::cout << protocols::trialKeysMarkdown();
    return 0;
  }
  if (a.files.empty()) throw UsageError("FILE", "give at least one protocol file");
  bool all_ok = true;
  nlohmann::ordered_json report = nlohmann::ordered_json::array();
  for (const auto& file : a.files) {
    const protocols::ProtocolLoad r = protocols::loadProtocolFile(file);
    nlohmann::ordered_json j;
    j["file"] = file;
    j["ok"] = r.protocol.has_value();
    j["errors"] = nlohmann::ordered_json::array();
    for (const auto& d : r.diagnostics) {
      std::cerr << protocols::formatDiagnostic(file, d) << '\n';
      j["errors"].push_back(
          {{"line", d.pos.line}, {"column", d.pos.column}, {"message", d.message}});
    }
    if (r.protocol) {
      const Extent e = extentOf(*r.protocol);
      j["study"] = r.protocol->study.name;
      j["version"] = r.protocol->study.version;
      j["blocks"] = r.protocol->blocks.size();
      j["scheduled_trials"] = e.trials;
      j["staircase_blocks"] = e.staircase_blocks;
      if (e.bounded) j["longest_s"] = e.longest_s;
      if (!a.json) {
        std::cout << file << ": ok: study '" << r.protocol->study.name << "' version "
                  << r.protocol->study.version << ", " << r.protocol->blocks.size() << " blocks, "
                  << e.trials << " scheduled trials";
        if (e.staircase_blocks > 0)
          std::cout << " + " << e.staircase_blocks << " staircase block(s)";
        std::cout << "; at most "
                  << (e.bounded ? minutes(e.longest_s)
                                : "(unbounded: a staircase stops on reversals only)")
                  << '\n';
      }
    } else {
      all_ok = false;
      // One problem is its own line; several get a count.
      if (r.diagnostics.size() > 1) {
        std::cerr << file << ": " << r.diagnostics.size() << " problems\n";
      }
    }
    report.push_back(std::move(j));
  }
  if (a.json) std::cout << nlohmann::ordered_json{{"files", report}}.dump(2) << '\n';
  return all_ok ? 0 : kExitUsage;
}

}  // namespace

void addCheckCommand(CLI::App& root, int& exit_code) {
  auto [cmd, args] = addSubcommand(
      root, exit_code, runProtocolCheck, "check",
      "Validate protocol files: every problem as file:line:column: message, exit code 2");
  cmd->add_option("FILE", args->files, "protocol files (TOML; protocols/README.md)");
  cmd->add_flag("--json", args->json, "print a JSON report on stdout (problems still on stderr)");
  cmd->add_flag("--keys-markdown", args->keys_markdown,
                "print the table of trial keys (markdown, as in protocols/README.md) and exit");
  cmd->footer("\nExample: balancelab check protocols/library/*.toml");
}

}  // namespace balance::app
