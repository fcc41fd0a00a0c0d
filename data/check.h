#pragma once
// balancelab export check: is the file sound, and what is in it. Read-only (it changes
// nothing, not even recovery): PRAGMA integrity_check and foreign_key_check, the schema
// version, row counts, sessions and trials by status, and every trial that did not end.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace balance::data {

struct UnfinishedTrial {
  std::int64_t trial_id = 0;
  std::int64_t session_id = 0;
  int trial_index = 0;
  std::string status;               // interrupted, running
  std::optional<double> end_t;      // s, last logged sample
  std::int64_t samples = 0;
  std::string reason;
};

struct CheckReport {
  std::string path;
  std::vector<std::string> integrity;  // "ok", or SQLite's messages
  std::int64_t foreign_key_violations = 0;
  int schema_version = 0;
  bool live_writer = false;            // a balancelab process is writing it now
  std::map<std::string, std::int64_t> counts;  // table -> rows
  std::map<std::string, std::int64_t> sessions_by_status, trials_by_status;
  std::int64_t dropped_samples = 0, dropped_frames = 0;
  std::vector<UnfinishedTrial> unfinished;  // interrupted, and running ones

  bool ok() const { return integrity.size() == 1 && integrity[0] == "ok" && foreign_key_violations == 0; }
};

// Throws DatabaseError when the file is not a balancelab database or cannot be read.
CheckReport checkDatabase(const std::string& path);

}  // namespace balance::data
