#pragma once
// What the one-file exports (HDF5, MAT) share beside their own containers: the five fields a
// file says of itself (docs/data.md: the file attributes / export_info), and the counts of
// their report, and the pass they make over the database (FileExportPass). One list and one
// pass, so the two formats cannot drift apart.

#include <cstdint>
#include <string>
#include <vector>

#include "data/column_table.h"
#include "data/database.h"
#include "data/export.h"
#include "data/export_tables.h"

namespace balance::data {

struct FileExportInfo {
  std::string format = "balancelab-export";
  std::int64_t format_version = 1;
  std::string database;  // the exported database's path
  std::int64_t schema_version = kSchemaVersion;
  std::string exported_utc;
};

// The pass every one-file export makes: a snapshot of the database and its plan; each trial's
// samples read in turn (the format writes them as they come, into its own container); then
// every table, sessions included, into tables(), and the snapshot ends; last, the report.
class FileExportPass {
 public:
  // Begins the snapshot and plans the export of o.selection.
  FileExportPass(TrialReader& reader, const FileExportOptions& o)
      : reader_(reader), o_(o), plan_(snapshotPlan(reader, o.selection)) {}

  const ExportPlan& plan() const { return plan_; }

  // Trial t's samples, each to on_sample(s) in step order, summed into its summary (returned,
  // and kept for the trials table); progress is reported every kProgressEvery samples.
  template <typename OnSample>
  const TrialSummary& readSamples(const TrialRecord& t, const OnSample& on_sample) {
    TrialSummary& sum = summaries_.emplace_back();
    reader_.forEachSample(t.id, [&](const StoredSample& s) {
      on_sample(s);
      sum.add(s);
      if (o_.progress && ++done_ % kProgressEvery == 0) o_.progress(done_, plan_.planned_samples);
    });
    samples_ += sum.samples;
    return sum;
  }

  // After the last trial: every table into tables(), then the snapshot ends. Returns the
  // export's UTC stamp.
  std::string writeTables() {
    written_ = data::writeTables(reader_, plan_, summaries_, tables_, true);
    std::string exported = utcNow();
    reader_.endSnapshot();
    return exported;
  }
  const ColumnTables& tables() const { return tables_; }

  // The report of the export, once its file is committed at o.path; the last progress call.
  ExportReport report() const {
    ExportReport r;
    r.files.push_back(o_.path);
    r.sessions = static_cast<int>(plan_.sessions.size());
    r.trials = static_cast<int>(plan_.trials.size());
    r.samples = samples_;
    r.events = written_.events;
    r.frames = written_.frames;
    r.identifications = written_.identifications;
    r.reaction_trials = written_.reaction_trials;
    if (o_.progress) o_.progress(done_, plan_.planned_samples);
    return r;
  }

 private:
  static ExportPlan snapshotPlan(TrialReader& reader, const TrialSelection& selection) {
    reader.beginSnapshot();
    return planExport(reader, selection);
  }

  TrialReader& reader_;
  const FileExportOptions& o_;
  const ExportPlan plan_;
  std::vector<TrialSummary> summaries_;
  ColumnTables tables_;
  TablesWritten written_;
  std::int64_t done_ = 0;
  std::int64_t samples_ = 0;
};

}  // namespace balance::data
