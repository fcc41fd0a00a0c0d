// balancelab replay: re-simulate a logged trial and compare it with its log (README "The
// trial database", "Replay"). Exit code 0 when every compared value is bit-identical, 1 when
// not, 2 for bad arguments, 3 for an unusable database.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli_util.h"
#include "app/commands.h"
#include "app/subcommand.h"
#include "data/replay.h"
#include "data/trial_config_json.h"
#include "sim/significant.h"

namespace balance::app {

namespace {

struct ReplayArgs {
  std::string db;
  std::string trial;
  std::string drive = "auto";
  bool json = false;
};

// Differences in the state's own units, printed exactly (they are expected to be 0).
std::string g17(double v) {
  return sim::significant(v, 17);
}

int runReplay(const ReplayArgs& a) {
  const auto trial = static_cast<std::int64_t>(parseCount(a.trial, "--trial"));
  data::ReplayDrive drive = data::ReplayDrive::Auto;
  if (a.drive == "model") {
    drive = data::ReplayDrive::Model;
  } else if (a.drive == "input") {
    drive = data::ReplayDrive::Input;
  } else if (a.drive == "command") {
    drive = data::ReplayDrive::Command;
  } else if (a.drive != "auto") {
    throw UsageError("--drive", quoteCut(a.drive) + " is not one of auto, model, input, command");
  }
  data::TrialReader reader(a.db);
  data::ReplayReport r;
  try {
    r = data::replayTrial(reader, trial, drive);
  } catch (const data::ConfigJsonError& e) {
    throw data::DatabaseError(a.db + ": trial " + a.trial + " has an unreadable config (" +
                              e.what() + ")");
  } catch (const std::invalid_argument& e) {
    throw UsageError(a.drive == "auto" ? "--trial" : "--drive", e.what());
  }
  if (a.json) {
    nlohmann::ordered_json j;
    j["database"] = a.db;
    j["trial_id"] = r.trial_id;
    j["drive"] = r.drive;
    j["steps_logged"] = r.steps_logged;
    j["steps_compared"] = r.steps_compared;
    j["complete"] = r.complete;
    if (!r.note.empty()) j["note"] = r.note;
    j["bit_identical"] = r.bit_identical;
    j["max_state_diff"] = r.max_state_diff;
    j["worst_state"] = r.worst_state;
    j["worst_step"] = r.worst_step;
    j["max_perceived_diff"] = r.max_perceived_diff;
    j["max_mv_cmd_diff"] = r.max_mv_cmd_diff;
    j["max_mv_diff"] = r.max_mv_diff;
    j["max_input_diff"] = r.max_input_diff;
    j["outcome_logged"] = r.outcome_logged ? nlohmann::ordered_json(*r.outcome_logged) : nullptr;
    j["survival_logged_s"] =
        r.survival_logged_s ? nlohmann::ordered_json(*r.survival_logged_s) : nullptr;
    j["fall_replayed_s"] = r.fall_replayed_s ? nlohmann::ordered_json(*r.fall_replayed_s) : nullptr;
    std::cout << j.dump(2) << '\n';
  } else {
    std::cout << "replayed trial " << r.trial_id << " of " << a.db << " (drive: " << r.drive
              << "): " << r.steps_compared << " of " << r.steps_logged
              << " logged steps compared\n";
    if (!r.note.empty()) std::cout << "note: " << r.note << '\n';
    std::cout << "largest state difference: " << g17(r.max_state_diff);
    if (r.worst_step >= 0) std::cout << " (" << r.worst_state << " at step " << r.worst_step << ")";
    std::cout << "\nperceived " << g17(r.max_perceived_diff) << ", mv_cmd "
              << g17(r.max_mv_cmd_diff) << ", mv " << g17(r.max_mv_diff) << ", input "
              << g17(r.max_input_diff) << '\n'
              << (r.bit_identical ? "bit-identical to the log\n" : "DIFFERS from the log\n");
  }
  return r.bit_identical ? 0 : 1;
}

}  // namespace

void addReplayCommand(CLI::App& root, int& exit_code) {
  auto [cmd, args] = addSubcommand(
      root, exit_code, runReplay, "replay",
      "Re-simulate a logged trial from its parameters, seed and inputs, and report the "
      "largest difference from the logged states (expected: exactly 0)");
  addDatabaseArgument(*cmd, args->db);
  cmd->add_option("--trial", args->trial, "the trial id (trials.csv: trial_id)")->required();
  cmd->add_option("--drive", args->drive,
                  "auto (model subject again, or the logged input), model, input, or command "
                  "(the logged commanded mv)")
      ->capture_default_str();
  cmd->add_flag("--json", args->json, "print one JSON object");
}

}  // namespace balance::app
