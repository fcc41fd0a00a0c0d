// balancelab export: a database to CSV/JSON Lines, or one HDF5 or MATLAB file, for analysis; export
// merge: databases from several machines into one; export check: integrity and contents (README
// "The trial database").

#include <sys/stat.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli_util.h"
#include "app/commands.h"
#include "app/progress_line.h"
#include "data/check.h"
#include "data/export.h"
#include "data/hdf5_export.h"
#include "data/mat_export.h"
#include "data/merge.h"
#include "data/trial_reader.h"

namespace balance::app {

namespace {

using Json = nlohmann::ordered_json;

struct ExportArgs {
  std::string db;
  std::string out;
  std::string format = "csv";
  std::string layout = "wide";
  std::string trials;
  std::string session;
  bool json = false;
};

struct MergeArgs {
  std::vector<std::string> sources;
  std::string out;
  bool json = false;
};

struct CheckArgs {
  std::string db;
  bool json = false;
};

// "3,5-9" -> {3,3}, {5,9}.
std::vector<std::pair<std::int64_t, std::int64_t>> parseTrialList(const std::string& text) {
  std::vector<std::pair<std::int64_t, std::int64_t>> out;
  for (const std::string& part : splitAtCommas(text)) {
    if (part.empty())
      throw UsageError("--trials", quoteCut(text) + " has an empty item; write e.g. 3,5-9");
    const std::size_t dash = part.find('-');
    const auto a = static_cast<std::int64_t>(parseCount(part.substr(0, dash), "--trials"));
    const auto b = dash == std::string::npos
                       ? a
                       : static_cast<std::int64_t>(parseCount(part.substr(dash + 1), "--trials"));
    if (b < a) throw UsageError("--trials", "range " + quoteCut(part) + " ends before it starts");
    out.emplace_back(a, b);
  }
  return out;
}

int runExport(const ExportArgs& a) {
  if (a.db.empty())
    throw UsageError("DB", "give the database to export (or: export merge, export check)");
  const bool one_file = a.format == "hdf5" || a.format == "mat";
  if (!one_file && a.format != "csv" && a.format != "jsonl") {
    throw UsageError("--format", quoteCut(a.format) + " is not one of csv, jsonl, hdf5, mat");
  }
  if (a.layout != "wide" && a.layout != "narrow") {
    throw UsageError("--layout", quoteCut(a.layout) + " is not one of wide, narrow");
  }
  if (one_file && a.layout != "wide") {
    throw UsageError("--layout", "applies to csv and jsonl; --format " + a.format +
                                     " keeps each trial's samples apart from its metadata anyway");
  }
  struct stat st {};
  const bool exists = ::stat(a.out.c_str(), &st) == 0;
  if (a.out.empty()) {
    throw UsageError("--out", one_file ? "give the file to write (e.g. lab." +
                                             std::string(a.format == "mat" ? "mat" : "h5") + ")"
                                       : "give the directory to write the files into");
  }
  if (one_file && (exists ? S_ISDIR(st.st_mode) : a.out.back() == '/')) {
    throw UsageError("--out", quoteCut(a.out) + " is a directory; --format " + a.format +
                                  " writes one file: give its name, e.g. " + a.out +
                                  (a.out.back() == '/' ? "" : "/") + "lab." +
                                  (a.format == "mat" ? "mat" : "h5"));
  }
  if (!one_file && exists && !S_ISDIR(st.st_mode)) {
    throw UsageError("--out", quoteCut(a.out) + " is not a directory: give a folder for the files");
  }
  data::ExportOptions o;
  o.out_dir = a.out;
  o.format = a.format == "jsonl" ? data::TableFormat::Jsonl : data::TableFormat::Csv;
  o.layout = a.layout == "narrow" ? data::SampleLayout::Narrow : data::SampleLayout::Wide;
  if (!a.session.empty())
    o.selection.session = static_cast<std::int64_t>(parseCount(a.session, "--session"));
  if (!a.trials.empty()) o.selection.trial_ranges = parseTrialList(a.trials);

  data::TrialReader reader(a.db);
  if (o.selection.session && !reader.session(*o.selection.session)) {
    throw UsageError("--session", "no session " + a.session + " in " + a.db);
  }
  for (const auto& [first, last] : o.selection.trial_ranges) {
    if (first == last && !reader.trial(first)) {
      throw UsageError("--trials", "no trial " + std::to_string(first) + " in " + a.db);
    }
  }
  if (reader.trials(o.selection).empty() && !o.selection.trial_ranges.empty()) {
    throw UsageError("--trials", "'" + a.trials + "' selects no trial of " + a.db);
  }
  // A write that fails (a full disk) is a file problem: data::ExportError, exit 3 (main.cpp).
  ProgressLine progress("balancelab export", "samples");
  o.progress = [&](std::int64_t done, std::int64_t total) { progress.update(done, total); };
  data::ExportReport r;
  if (one_file) {
    const data::FileExportOptions f{a.out, o.selection, o.progress};
    r = a.format == "hdf5" ? data::exportHdf5(reader, a.db, f) : data::exportMat(reader, a.db, f);
  } else {
    r = data::exportDatabase(reader, a.db, o);
  }
  progress.finish();
  if (a.json) {
    Json j;
    j["database"] = a.db;
    j["out"] = a.out;
    j["sessions"] = r.sessions;
    j["trials"] = r.trials;
    j["samples"] = r.samples;
    j["events"] = r.events;
    j["frames"] = r.frames;
    j["identifications"] = r.identifications;
    j["reaction_trials"] = r.reaction_trials;
    j["files"] = r.files;
    std::cout << j.dump(2) << '\n';
  } else {
    std::cout << "exported " << r.sessions << " sessions, " << r.trials << " trials, " << r.samples
              << " samples from " << a.db << ":\n";
    for (const std::string& f : r.files) std::cout << "  " << f << '\n';
  }
  return 0;
}

int runMerge(const MergeArgs& a) {
  if (a.out.empty())
    throw UsageError("--out", "give the database to merge into (created if missing)");
  data::MergeReport r;
  try {
    r = data::mergeDatabases(a.sources, a.out);
  } catch (const std::invalid_argument& e) {
    throw UsageError("--out", e.what());
  }
  if (a.json) {
    Json j;
    j["out"] = r.target;
    j["sources"] = a.sources;
    j["sessions_added"] = r.sessions_added;
    j["duplicates_skipped"] = r.duplicates;
    j["trials_added"] = r.trials_added;
    j["samples_added"] = r.samples_added;
    j["identifications_added"] = r.identifications_added;
    j["conflicts"] = Json::array();
    for (const auto& c : r.conflicts) {
      j["conflicts"].push_back({{"kind", c.kind},
                                {"source", c.source},
                                {"source_session_id", c.source_session_id},
                                {"target_session_id", c.target_session_id},
                                {"uuid", c.uuid},
                                {"study", c.study},
                                {"subject", c.subject},
                                {"session_number", c.session_number},
                                {"detail", c.detail}});
    }
    std::cout << j.dump(2) << '\n';
  } else {
    std::cout << "merged into " << r.target << ": " << r.sessions_added << " sessions added ("
              << r.trials_added << " trials, " << r.samples_added << " samples, "
              << r.identifications_added << " identifications), " << r.duplicates
              << " already there\n";
    for (const auto& c : r.conflicts)
      std::cout << "conflict (" << c.kind << "): " << c.detail << '\n';
  }
  return 0;
}

int runCheck(const CheckArgs& a) {
  const data::CheckReport r = data::checkDatabase(a.db);
  if (a.json) {
    Json j;
    j["database"] = r.path;
    j["ok"] = r.ok();
    j["integrity"] = r.integrity;
    j["foreign_key_violations"] = r.foreign_key_violations;
    j["schema_version"] = r.schema_version;
    j["live_writer"] = r.live_writer;
    j["counts"] = r.counts;
    j["sessions_by_status"] = r.sessions_by_status;
    j["trials_by_status"] = r.trials_by_status;
    j["dropped_samples"] = r.dropped_samples;
    j["dropped_frames"] = r.dropped_frames;
    j["unfinished_trials"] = Json::array();
    for (const auto& u : r.unfinished) {
      j["unfinished_trials"].push_back({{"trial_id", u.trial_id},
                                        {"session_id", u.session_id},
                                        {"trial", u.trial_index},
                                        {"status", u.status},
                                        {"end_t", u.end_t ? Json(*u.end_t) : Json(nullptr)},
                                        {"samples", u.samples},
                                        {"reason", u.reason}});
    }
    std::cout << j.dump(2) << '\n';
  } else {
    std::cout << r.path << ": " << (r.ok() ? "ok" : "DAMAGED") << ", schema version "
              << r.schema_version << (r.live_writer ? ", being written by a running session" : "")
              << '\n';
    if (!r.ok()) {
      for (const auto& m : r.integrity) std::cout << "  integrity: " << m << '\n';
      if (r.foreign_key_violations > 0) {
        std::cout << "  " << r.foreign_key_violations << " rows refer to missing rows\n";
      }
    }
    std::cout << " ";
    for (const auto& [table, n] : r.counts) std::cout << ' ' << table << ' ' << n;
    std::cout << "\n  sessions:";
    for (const auto& [s, n] : r.sessions_by_status) std::cout << ' ' << s << ' ' << n;
    std::cout << "\n  trials:";
    for (const auto& [s, n] : r.trials_by_status) std::cout << ' ' << s << ' ' << n;
    std::cout << "\n  dropped samples " << r.dropped_samples << ", dropped frames "
              << r.dropped_frames << '\n';
    for (const auto& u : r.unfinished) {
      std::cout << "  trial " << u.trial_id << " (session " << u.session_id << ", #"
                << u.trial_index << ") " << u.status << ", " << u.samples << " samples";
      if (u.end_t) std::cout << " up to t = " << *u.end_t << " s";
      std::cout << '\n';
    }
  }
  return r.ok() ? 0 : kExitData;
}

}  // namespace

void addExportCommand(CLI::App& root, int& exit_code) {
  auto ex = std::make_shared<ExportArgs>();
  auto mg = std::make_shared<MergeArgs>();
  auto ck = std::make_shared<CheckArgs>();
  CLI::App* cmd = root.add_subcommand(
      "export",
      "Export a trial database for analysis (samples.csv, trials.csv, events.csv, "
      "frames.csv, sessions.json; or one HDF5 or MATLAB file); 'export merge' and 'export "
      "check' below");
  cmd->require_subcommand(0, 1);
  cmd->add_option("DB", ex->db, "the database (.db written by balancelab)");
  cmd->add_option("--out", ex->out,
                  "directory for the files (created if missing); with hdf5 or mat: the file");
  cmd->add_option("--format", ex->format,
                  "csv, jsonl (JSON Lines), hdf5 (one .h5 file) or mat (one MATLAB v7 file)")
      ->capture_default_str();
  cmd->add_option("--layout", ex->layout,
                  "samples.csv: wide (trial columns on every row) or narrow (trial_id only; "
                  "join trials.csv: for large studies)")
      ->capture_default_str();
  cmd->add_option("--trials", ex->trials, "trial ids to export, e.g. 3,5-9 (default: all)");
  cmd->add_option("--session", ex->session, "only this session id");
  cmd->add_flag("--json", ex->json, "print a JSON summary");

  CLI::App* merge = cmd->add_subcommand(
      "merge",
      "Merge databases from several machines into one; the same session is kept once, "
      "clashing claims are reported");
  merge->add_option("SOURCES", mg->sources, "databases to merge")->required();
  merge->add_option("--out", mg->out, "the merged database (created if missing)")->required();
  merge->add_flag("--json", mg->json, "print a JSON report");

  CLI::App* check = cmd->add_subcommand(
      "check",
      "Check a database: integrity, schema version, counts, unfinished trials (exit 3 "
      "if damaged)");
  check->add_option("DB", ck->db, "the database")->required();
  check->add_flag("--json", ck->json, "print a JSON report");

  merge->callback([mg, &exit_code] { exit_code = runMerge(*mg); });
  check->callback([ck, &exit_code] { exit_code = runCheck(*ck); });
  cmd->callback([merge, check, ex, &exit_code] {
    if (merge->parsed() || check->parsed()) return;
    exit_code = runExport(*ex);
  });
}

}  // namespace balance::app
