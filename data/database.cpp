#include "data/database.h"

#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <chrono>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <random>

#include "data/database_create.h"
#include "data/health_check.h"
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

// Recognises the file. Throws DatabaseError for anything but a balancelab database this
// version can read.
void recognise(Db& db) {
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
    // An older version is read as it is; a writer migrates it (migrate()).
    return;
  }
  if (app_id == 0 && objects == 0) {
    throw DatabaseError(path +
                        ": an SQLite file with no tables, not a balancelab database: give a .db "
                        "written by balancelab, or a new file name");
  }
  throw DatabaseError(path + ": not a balancelab database (an SQLite file with application_id " +
                      hex32(app_id) + " and " + std::to_string(objects) +
                      " schema objects): give a .db written by balancelab, or a new file name");
}

// Brings a file of an older schema version up to kSchemaVersion, in one transaction: every
// step adds, none changes what version 1 stored, so a version-1 reader's data stay as they are.
void migrate(Db& db) {
  const int from = schemaVersion(db);
  if (from >= kSchemaVersion) return;
  const std::string what = "migrating the schema from version " + std::to_string(from) + " to " +
                           std::to_string(kSchemaVersion);
  Transaction tx(db);
  if (from < 2) db.exec(kIdentificationsSql, what);
  if (from < 3) db.exec(kReactionSql, what);
  db.exec("PRAGMA user_version = " + std::to_string(kSchemaVersion), what);
  tx.commit(what);
}

bool hasWal(const std::string& path) {
  struct stat st {};
  return ::stat((path + "-wal").c_str(), &st) == 0 && st.st_size > 0;
}

bool onReadOnlyFileSystem(const std::string& path) {
  struct statvfs fs {};
  return ::statvfs(path.c_str(), &fs) == 0 && (fs.f_flag & ST_RDONLY) != 0;
}

// Why a reader cannot write the file (recover it), or "" when it can.
std::string writeProblem(const std::string& path) {
  if (onReadOnlyFileSystem(path)) return "it is on a read-only file system";
  if (::access(path.c_str(), W_OK) != 0) return "the file is read-only";
  // SQLite writes its -wal and -shm files beside the database (the file a link points to).
  char real[PATH_MAX];
  const std::string file = ::realpath(path.c_str(), real) != nullptr ? real : path;
  if (::access(folderOf(file).c_str(), W_OK | X_OK) != 0) return "its folder is read-only";
  return "";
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

int schemaVersion(Db& db) {
  return static_cast<int>(db.queryInt("PRAGMA user_version", kRecognising));
}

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
  const auto ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()) % 1000;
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
  bool exists = ::stat(path.c_str(), &st) == 0;
  if (exists && S_ISDIR(st.st_mode)) {
    throw DatabaseError(path + ": is a directory: give the path of a database file");
  }
  if (exists && !S_ISREG(st.st_mode)) {
    throw DatabaseError(path +
                        ": not a regular file (a device, a pipe or a socket): give the path of "
                        "a database file");
  }
  struct stat as_link {};
  if (!exists && ::lstat(path.c_str(), &as_link) == 0) {
    throw DatabaseError(path +
                        ": a symbolic link to a file that does not exist: fix the link, or give "
                        "the database's own path");
  }
  if (!exists && mode != OpenMode::Write) {
    throw DatabaseError(path +
                        ": no such database file: give the path of a .db written by "
                        "balancelab");
  }
  if (!exists) {
    createDatabaseFile(path);
    exists = ::stat(path.c_str(), &st) == 0;
  }
  if (exists && st.st_size == 0 && !hasWal(path)) {
    // balancelab never leaves one (data/database_create.h); every command refuses it alike.
    throw DatabaseError(path +
                        ": an empty file (0 bytes), not a balancelab database (perhaps left by "
                        "a program killed while creating it): delete it, or give a new file "
                        "name");
  }

  bool read_only = mode != OpenMode::Write;
  if (mode == OpenMode::Write) {
    d.lock = std::make_unique<WriterLock>(path);
    if (d.lock->busy()) {
      const int pid = d.lock->holderPid();
      throw DatabaseError(path + ": in use by another balancelab process" +
                          (pid > 0 ? " (pid " + std::to_string(pid) + ")" : std::string()) +
                          ": wait for its session to end, or use another file");
    }
    if (!d.lock->held()) {
      throw DatabaseError(path + ": cannot open it (" + d.lock->error() +
                          "): check the path and its permissions");
    }
    if (::access(path.c_str(), W_OK) != 0) {
      throw DatabaseError(path +
                          ": the database is read-only (no write permission for this user): "
                          "make it writable, or give another file name");
    }
  } else if (mode == OpenMode::Read) {
    d.lock = std::make_unique<WriterLock>(path);
    d.live_writer = d.lock->busy();
    // Nobody writes it and it can be written: recover what needs it first.
    if (d.lock->held() && writeProblem(path).empty()) {
      read_only = false;
    } else {
      d.lock.reset();
    }
  } else {
    d.live_writer = WriterLock::isHeldByOther(path);
  }

  // Where nothing can change the file (a read-only file system, or a folder this user cannot
  // write, where SQLite cannot make the -shm file a WAL reader needs), it is read immutable.
  bool immutable = read_only && !d.live_writer && onReadOnlyFileSystem(path);
  const auto openDb = [&](bool ro, bool imm, bool keep_wal = false) {
    auto db = std::make_unique<Db>(path, false, ro, imm);
    if (keep_wal) db->keepWalOnClose();
    if (!imm) db->exec("PRAGMA busy_timeout = 5000", "setting the busy timeout");
    recognise(*db);
    return db;
  };
  try {
    d.db = openDb(read_only, immutable);
  } catch (const DatabaseError&) {
    if (!read_only || immutable || d.live_writer) throw;
    if (writeProblem(path).empty()) {
      // The -wal a killed writer left needs its index rebuilt, which a read-only connection
      // cannot do (SQLITE_READONLY_RECOVERY): open read-write, write nothing, keep the -wal.
      d.db = openDb(false, false, true);
    } else {
      d.db = openDb(true, true);
      immutable = true;
    }
  }
  Db& db = *d.db;
  if (mode == OpenMode::Write) {
    if (!d.lock->isFile(path)) {
      throw DatabaseError(path + ": the file was replaced while it was being opened: retry");
    }
    checkBeforeWriting(db);
    setWriterPragmas(db, options);
    migrate(db);
  }
  db.exec("PRAGMA foreign_keys = ON", "enabling foreign keys");

  if (!read_only) {
    const RecoveryReport r = recoverInterrupted(db);
    if (!r.summary.empty()) report(options, r.summary);
    if (mode == OpenMode::Read) d.lock.reset();  // recovered: let a writer in again
  } else if (!d.live_writer && mode == OpenMode::Read) {
    const std::string why = writeProblem(path);
    const std::int64_t sessions = db.queryInt(
        "SELECT count(*) FROM sessions WHERE status = 'running'", "looking for unfinished rows");
    const std::int64_t trials = db.queryInt("SELECT count(*) FROM trials WHERE status = 'running'",
                                            "looking for unfinished rows");
    if (sessions + trials > 0) {
      report(options, path + ": recovery was not possible (" + why + "): " +
                          std::to_string(sessions) + (sessions == 1 ? " session" : " sessions") +
                          " and " + std::to_string(trials) + (trials == 1 ? " trial" : " trials") +
                          " left unfinished by a process that ended are shown as 'running'; "
                          "copy the file somewhere writable and open it there to mark them "
                          "interrupted");
    }
    if (immutable && hasWal(path)) {
      report(options, path + "-wal: its last commits cannot be read here (" + why +
                          "): copy the database with its -wal file somewhere writable to read "
                          "them");
    }
  }
  return d;
}

}  // namespace balance::data
