#pragma once
// The export as one HDF5 file (docs/data.md "HDF5"), for studies too large for CSV:
//   /                      attributes: format "balancelab-export", format_version, database,
//                          schema_version, exported_utc
//   /trial_<id>/<column>   a trial's samples, one 1-D dataset per column (step int64, the rest
//                          float64, attribute "unit"), chunked, shuffle + deflate; the group's
//                          attributes are the trial's row of /trials (config_json included)
//   /trials, /sessions, /events, /frames   tables: 1-D compound datasets, one member per
//                          column (int64, float64 or variable-length UTF-8 text), as
//                          trials.csv, sessions.json, events.csv, frames.csv hold them
// Values are the database's bit for bit (a NULL state value, SQLite's NaN, is NaN).

#include "data/export.h"
#include "data/shuffle_deflate.h"

namespace balance::data {

// Throws DatabaseError (reading), ExportError (writing: nothing is left under options.path).
ExportReport exportHdf5(TrialReader& reader, const std::string& db_path,
                        const FileExportOptions& options);

// How the sample datasets are deflated (docs/data.md "Size and speed"): level 1 gave nearly
// the size of 6 at about three times the speed on this data.
inline constexpr DeflateSettings kSampleDeflate{1, 3};

}  // namespace balance::data
