#include "data/database.h"

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <random>

#include "data/recovery.h"
#include "data/schema_sql.h"

namespace balance::data {

namespace {

constexpr const char* kRecognising = "reading its header";

std::string hex32(std::int64_t v) {
  char buf[16];
  std::snprintf(buf, sizeof(buf), "0x%08X", static_cast<unsigned>(v & 0xffffffff));
  return buf;
}

void createSchema(Db& db) {
  Transaction tx(db);
  db.exec(kSchemaSql, "creating the schema");
  db.exec("PRAGMA application_id = " + std::to_string(kApplicationId), "creating the schema");
  db.exec("PRAGMA user_version = " + std::to_string(kSchemaVersion), "creating the schema");
  Statement info(db, "INSERT INTO store_info (key, value) VALUES ('created_utc', ?1)");
  info.bind(1, utcNow()).run("creating the schema");
  tx.commit("creating the schema");
}

// Recognises the file; creates the schema in an empty one when `may_create`. Throws
// DatabaseError for anything else.
void recognise(Db& db, bool may_create) {
  const std::string& path = db.path();
  const std::int64_t app_id = db.queryInt("PRAGMA application_id", kRecognising);
  const std::int64_t version = db.queryInt("PRAGMA user_version", kRecognising);
  const std::int64_t objects = db.queryInt("SELECT count(*) FROM sqlite_schema", kRecognising);
  if (app_id == kApplicationId) {
    if (version > kSchemaVersion) {
      throw DatabaseError(path + ": written by a newer balancelab (schema version " +
                          std::to_string(version) + "; this balancelab reads up to " +
                          std::to_string(kSchemaVersion) + "): upgrade balancelab to open it");
    }
    if (version < 1) {
      throw DatabaseError(path + ": a balancelab database with an invalid schema version (" +
                          std::to_string(version) + "): it is damaged; restore a copy");
    }
    // version == kSchemaVersion: nothing to migrate (version 1 is the first).
    return;
  }
  if (app_id == 0 && objects == 0) {
    if (!may_create) {
      throw DatabaseError(path + ": an empty file, not a balancelab database: give a .db written "
                                 "by balancelab");
    }
    createSchema(db);
    return;
  }
  throw DatabaseError(path + ": not a balancelab database (an SQLite file with application_id " +
                      hex32(app_id) + " and " + std::to_string(objects) +
                      " schema objects): give a .db written by balancelab, or a new file name");
}

void report(const OpenOptions& o, const std::string& line) {
  if (o.notice) {
    o.notice(line);
  } else {
    std::cerr << "balancelab: " << line << '\n';
  }
}

void setWriterPragmas(Db& db, const OpenOptions& o) {
  const std::string mode = db.queryText("PRAGMA journal_mode = WAL", "switching to WAL mode");
  if (mode != "wal") {
    throw DatabaseError(db.path() + ": cannot use write-ahead logging (journal mode '" + mode +
                        "'): put the database on a local disk");
  }
  db.exec(o.synchronous_full ? "PRAGMA synchronous = FULL" : "PRAGMA synchronous = NORMAL",
          "setting the synchronous mode");
  if (o.max_page_count > 0) {
    db.queryInt("PRAGMA max_page_count = " + std::to_string(o.max_page_count),
                "setting the size limit");
  }
}

}  // namespace

std::string randomUuid() {
  // An identifier, not a simulation's randomness: the OS entropy source, not sim/rng.h.
  std::random_device rd;
  std::uint8_t b[16];
  for (int i = 0; i < 16; i += 4) {
    const std::uint32_t v = rd();
    for (int k = 0; k < 4; ++k) b[i + k] = static_cast<std::uint8_t>(v >> (8 * k));
  }
  b[6] = static_cast<std::uint8_t>((b[6] & 0x0f) | 0x40);
  b[8] = static_cast<std::uint8_t>((b[8] & 0x3f) | 0x80);
  char out[37];
  std::snprintf(out, sizeof(out),
                "%02x%02x%02x%02x-%02x%02x-%02x%02x-%02x%02x-%02x%02x%02x%02x%02x%02x", b[0], b[1],
                b[2], b[3], b[4], b[5], b[6], b[7], b[8], b[9], b[10], b[11], b[12], b[13], b[14],
                b[15]);
  return out;
}

std::string utcNow() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t secs = std::chrono::system_clock::to_time_t(now);
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()) %
                  1000;
  std::tm tm{};
  gmtime_r(&secs, &tm);
  char buf[40];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%S", &tm);
  char out[48];
  std::snprintf(out, sizeof(out), "%s.%03dZ", buf, static_cast<int>(ms.count()));
  return out;
}

Database openDatabase(const std::string& path, OpenMode mode, const OpenOptions& options) {
  Database d;
  struct stat st {};
  const bool exists = ::stat(path.c_str(), &st) == 0;
  if (exists && S_ISDIR(st.st_mode)) {
    throw DatabaseError(path + ": is a directory: give the path of a database file");
  }
  if (!exists && mode != OpenMode::Write) {
    throw DatabaseError(path + ": no such database file: give the path of a .db written by "
                               "balancelab");
  }

  bool read_only = mode == OpenMode::Inspect;
  if (mode == OpenMode::Write) {
    d.lock = std::make_unique<WriterLock>(path);
    if (d.lock->busy()) {
      const int pid = d.lock->holderPid();
      throw DatabaseError(path + ": in use by another balancelab process" +
                          (pid > 0 ? " (pid " + std::to_string(pid) + ")" : std::string()) +
                          ": wait for its session to end, or use another file");
    }
    if (!d.lock->held()) {
      throw DatabaseError(path + ": cannot create the lock file next to the database (" +
                          d.lock->error() + "): the directory must be writable");
    }
  } else if (mode == OpenMode::Read) {
    read_only = true;
    if (::access(path.c_str(), W_OK) == 0) {
      d.lock = std::make_unique<WriterLock>(path);
      d.live_writer = d.lock->busy();
      if (d.lock->held()) read_only = false;  // nobody writes it: recover what needs it
    }
  } else {
    d.live_writer = WriterLock::isHeldByOther(path);
  }

  d.db = std::make_unique<Db>(path, mode == OpenMode::Write, read_only);
  Db& db = *d.db;
  if (mode == OpenMode::Write && db.isReadOnly()) {
    throw DatabaseError(path + ": the database is read-only (no write permission for this user): "
                               "make it writable, or give another file name");
  }
  db.exec("PRAGMA busy_timeout = 5000", "setting the busy timeout");
  recognise(db, mode == OpenMode::Write);
  if (mode == OpenMode::Write) setWriterPragmas(db, options);
  db.exec("PRAGMA foreign_keys = ON", "enabling foreign keys");

  if (d.lock && d.lock->held()) {
    const RecoveryReport r = recoverInterrupted(db);
    if (!r.summary.empty()) report(options, r.summary);
    if (mode == OpenMode::Read) d.lock.reset();  // recovered: let a writer in again
  }
  return d;
}

}  // namespace balance::data
