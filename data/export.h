#pragma once
// Export of a database for analysis (docs/data.md "Exported files"):
//   samples.csv  long format, one row per sample; in the wide layout with its subject,
//                session, block, trial and condition columns repeated, so a data frame loads
//                it directly; in the narrow layout with only trial_id (join trials.csv)
//   trials.csv   one row per trial: condition, outcome, survival time, RMS of each state,
//                mean and SD of the input and of the mv
//   events.csv, frames.csv   one row per event / displayed frame
//   identifications.csv      one row per stored identification of an exported trial
//                            (data/identifications.h; header only when there is none)
//   reaction_trials.csv      one row per exported reaction-time trial (data/reaction_trials.h:
//                            stimulus, onset, response, RT, flags; header only when none)
//   sessions.json            provenance of every exported session
// With TableFormat::Jsonl the tables are .jsonl files instead (one JSON object per line).
// One file holding all of it: data/hdf5_export.h, data/mat_export.h.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "data/table_writer.h"
#include "data/trial_reader.h"

namespace balance::data {

// samples.csv's trial columns: on every row (Wide), or only trial_id (Narrow: the rest is in
// trials.csv, joined on trial_id; a third of the size, the layout for large studies).
enum class SampleLayout { Wide, Narrow };

// Called now and then during an export with the samples written so far and the number
// expected (the trials' n_samples; a running trial's logged count may exceed it).
using ExportProgress = std::function<void(std::int64_t done, std::int64_t total)>;

struct ExportOptions {
  std::string out_dir;  // created if missing
  TableFormat format = TableFormat::Csv;
  SampleLayout layout = SampleLayout::Wide;
  TrialSelection selection;
  ExportProgress progress;  // optional
};

// The single-file formats (data/hdf5_export.h, data/mat_export.h).
struct FileExportOptions {
  std::string path;  // the file; written as <path>.partial-XXXXXX and renamed when complete
  TrialSelection selection;
  ExportProgress progress;  // optional
  // Threads that compress the HDF5 sample chunks while the database is read; 0 leaves the
  // compression to HDF5's own filters on the calling thread (the reference the export
  // benchmark measures against). The file's values are the same for any number.
  int compress_threads = 2;
};

struct ExportReport {
  int sessions = 0;
  int trials = 0;
  std::int64_t samples = 0;
  std::int64_t events = 0;
  std::int64_t frames = 0;
  std::int64_t identifications = 0;
  std::int64_t reaction_trials = 0;
  std::vector<std::string> files;
};

// Throws DatabaseError (reading), ExportError (writing).
ExportReport exportDatabase(TrialReader& reader, const std::string& db_path,
                            const ExportOptions& options);

// The exported column names, in order (docs/data.md lists them with units).
std::vector<std::string> sampleColumns(const std::vector<std::string>& param_names,
                                       SampleLayout layout = SampleLayout::Wide);
std::vector<std::string> trialColumns(const std::vector<std::string>& param_names);

// How often an exporter calls ExportProgress: every this many samples.
inline constexpr std::int64_t kProgressEvery = 65536;

}  // namespace balance::data
