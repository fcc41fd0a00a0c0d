#pragma once
// The export as one MATLAB v7 file (MAT 5 format, zlib-compressed variables; MATLAB `load`,
// GNU Octave `load`, scipy.io.loadmat) (docs/data.md "MATLAB"):
//   trial_<id>   one struct per trial: its sample columns as N x 1 vectors (step int64, the
//                rest double), `units` (a struct: the unit of each column), and the trial's
//                row of `trials` as fields (config_json included)
//   trials, sessions, events   1 x N struct arrays, one element per row, one field per
//                column (int64, double or char)
//   frames       one struct of N x 1 columns (a row per displayed frame: a struct array
//                would spend a MATLAB value on every cell)
//   export_info  format, format_version, database, schema_version, exported_utc
// Values are the database's bit for bit. The MAT 5 format limits a variable to 2^31 bytes:
// a trial of more than ~15 million samples needs the HDF5 export.

#include "data/export.h"

namespace balance::data {

// Throws DatabaseError (reading), ExportError (writing: nothing is left under options.path;
// also for a trial too large for the format).
ExportReport exportMat(TrialReader& reader, const std::string& db_path,
                       const FileExportOptions& options);

}  // namespace balance::data
