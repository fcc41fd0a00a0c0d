#pragma once
// Opening a balancelab database: recognising it (application_id and schema version),
// creating the schema in a new file, refusing what cannot be used with one clear line
// (DatabaseError), and recovering what a killed writer left behind (data/recovery.h).
//
// Schema history (PRAGMA user_version):
//   1  first version (data/schema.sql)
//   2  adds the identifications table (data/schema_identifications.sql)
// A file with a newer version is refused (it was written by a newer balancelab). An older one
// is read as it is (a reader never writes to upgrade it: a version-1 file has no
// identifications, and readers see none) and migrated in place, in one transaction, when it is
// opened for writing (OpenMode::Write).

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "data/sqlite_db.h"
#include "data/writer_lock.h"

namespace balance::data {

inline constexpr int kSchemaVersion = 3;
inline constexpr std::int32_t kApplicationId = 0x424C6162;  // "BLab"

enum class OpenMode {
  Write,    // create if missing; must be writable; takes the writer lock; recovers
  Read,     // must exist; recovers first when the file is writable and no writer is live
  Inspect,  // must exist; read-only, changes nothing (export check)
};

struct OpenOptions {
  bool synchronous_full = false;    // PRAGMA synchronous = FULL instead of NORMAL (Write)
  std::int64_t max_page_count = 0;  // PRAGMA max_page_count, 0 = SQLite's default (Write)
  // One-line notices (recovery); nullptr prints them on stderr.
  std::function<void(const std::string&)> notice;
};

struct Database {
  std::unique_ptr<WriterLock> lock;  // held in Write mode (and in Read mode while recovering)
  std::unique_ptr<Db> db;
  bool live_writer = false;  // Read/Inspect: another process is writing it now
};

// The schema version of an open database (PRAGMA user_version).
int schemaVersion(Db& db);

// Throws DatabaseError (one line: the file, what is wrong, what to do).
Database openDatabase(const std::string& path, OpenMode mode, const OpenOptions& options = {});

// A random version-4 UUID (identifies a session across machines: merge).
std::string randomUuid();

// ISO 8601 UTC with milliseconds, e.g. 2026-12-13T20:29:46.123Z.
std::string utcNow();

}  // namespace balance::data
