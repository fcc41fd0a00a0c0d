#pragma once
// What the one-file exports (HDF5, MAT) share beside their own containers: the five fields a
// file says of itself (docs/data.md: the file attributes / export_info), and the counts of
// their report. One list, so the two formats cannot drift apart.

#include <cstdint>
#include <string>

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

// The report of an export written to `path`: the plan's sessions and trials, the tables' rows
// (the samples are counted as they are read).
inline void countExported(ExportReport& report, const std::string& path, const ExportPlan& plan,
                          const TablesWritten& n) {
  report.files.push_back(path);
  report.sessions = static_cast<int>(plan.sessions.size());
  report.trials = static_cast<int>(plan.trials.size());
  report.events = n.events;
  report.frames = n.frames;
  report.identifications = n.identifications;
  report.reaction_trials = n.reaction_trials;
}

}  // namespace balance::data
