#pragma once
// Recovery of what a killed or crashed writer left behind: trials and sessions still marked
// "running" while no process holds the writer lock (data/writer_lock.h). They become
// "interrupted", with the sim time of the trial's last committed sample (end_t) and the wall
// time of the session's last commit (ended_utc); every committed sample is kept. SQLite
// itself has already rolled back the uncommitted batch (WAL recovery) when the file opened.

#include <cstdint>
#include <string>

#include "data/sqlite_db.h"

namespace balance::data {

struct RecoveryReport {
  int sessions = 0;            // sessions marked interrupted
  int trials = 0;              // trials marked interrupted
  std::int64_t samples = 0;    // samples those trials keep
  std::string summary;         // one line for stderr; empty when nothing was recovered
};

// The caller holds the writer lock. Runs in one transaction. Throws DatabaseError.
RecoveryReport recoverInterrupted(Db& db);

}  // namespace balance::data
