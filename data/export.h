#pragma once
// Export of a database for analysis (README "The trial database", "Export"):
//   samples.csv  long format, one row per sample with its subject, session, block, trial and
//                condition columns repeated, so a data frame loads it directly
//   trials.csv   one row per trial: condition, outcome, survival time, RMS of each state,
//                mean and SD of the input and of the mv
//   events.csv, frames.csv   one row per event / displayed frame
//   identifications.csv      one row per stored identification of an exported trial
//                            (data/identifications.h; header only when there is none)
//   sessions.json            provenance of every exported session
// With TableFormat::Jsonl the tables are .jsonl files instead (one JSON object per line).

#include <cstdint>
#include <string>
#include <vector>

#include "data/table_writer.h"
#include "data/trial_reader.h"

namespace balance::data {

struct ExportOptions {
  std::string out_dir;  // created if missing
  TableFormat format = TableFormat::Csv;
  TrialSelection selection;
};

struct ExportReport {
  int sessions = 0;
  int trials = 0;
  std::int64_t samples = 0;
  std::int64_t events = 0;
  std::int64_t frames = 0;
  std::int64_t identifications = 0;
  std::vector<std::string> files;
};

// Throws DatabaseError (reading), ExportError (writing).
ExportReport exportDatabase(TrialReader& reader, const std::string& db_path,
                            const ExportOptions& options);

// The exported column names, in order (README lists them with units).
std::vector<std::string> sampleColumns(const std::vector<std::string>& param_names);
std::vector<std::string> trialColumns(const std::vector<std::string>& param_names);

}  // namespace balance::data
