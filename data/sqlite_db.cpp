#include "data/sqlite_db.h"

#include <sqlite3.h>

#include <cstdio>
#include <utility>

namespace balance::data {

std::string describeSqliteError(const std::string& path, int rc, std::string_view doing,
                                std::string_view sqlite_message) {
  const std::string what = " while " + std::string(doing);
  const std::string detail = " (SQLite: " + std::string(sqlite_message) + ")";
  switch (rc & 0xff) {
    case SQLITE_FULL:
      return path + ": the disk is full (or the database reached its size limit)" + what +
             "; everything committed before is kept: free space and start a new session";
    case SQLITE_READONLY:
      return path + ": the database is read-only" + what +
             ": give write permission to the file and its directory, or copy it elsewhere";
    case SQLITE_NOTADB:
      return path +
             ": not a balancelab database (not an SQLite file): give a .db file written "
             "by balancelab, or a new file name";
    case SQLITE_CORRUPT:
      return path + ": the database is corrupt" + what + detail +
             ": run 'balancelab export check' on it and restore a copy";
    case SQLITE_CANTOPEN:
      return path + ": cannot open the database" + what + detail +
             ": check the path, and that its directory exists and is writable";
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
      return path + ": the database is locked by another program" + what +
             ": close the other program and retry";
    case SQLITE_IOERR:
      return path + ": disk I/O error" + what + detail +
             "; everything committed before is kept: check the disk (space, quota, removal)";
    case SQLITE_PERM:
    case SQLITE_AUTH:
      return path + ": permission denied" + what + ": check the file's permissions";
    default:
      return path + ": database error" + what + detail;
  }
}

namespace {

// "file:" URI of a path (RFC 3986 escapes for what a URI would read otherwise).
std::string fileUri(const std::string& path) {
  std::string uri = "file:";
  for (const char c : path) {
    if (c == '%' || c == '?' || c == '#' || static_cast<unsigned char>(c) < 0x20) {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X", static_cast<unsigned char>(c));
      uri += buf;
    } else {
      uri += c;
    }
  }
  return uri;
}

}  // namespace

Db::Db(const std::string& path, bool create, bool read_only, bool immutable) : path_(path) {
  int flags = read_only || immutable ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE;
  if (create && !read_only && !immutable) flags |= SQLITE_OPEN_CREATE;
  // One connection is used by one thread at a time (the writer thread owns its own).
  flags |= SQLITE_OPEN_NOMUTEX;
  const std::string name = immutable ? fileUri(path) + "?immutable=1" : path;
  if (immutable) flags |= SQLITE_OPEN_URI;
  const int rc = sqlite3_open_v2(name.c_str(), &db_, flags, nullptr);
  if (rc != SQLITE_OK) {
    const std::string msg = db_ != nullptr ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close(db_);
    db_ = nullptr;
    throw DatabaseError(describeSqliteError(path, rc, "opening it", msg));
  }
  sqlite3_extended_result_codes(db_, 1);
}

Db::~Db() {
  sqlite3_close(db_);
}

void Db::fail(int rc, std::string_view doing) const {
  throw DatabaseError(describeSqliteError(path_, rc, doing, sqlite3_errmsg(db_)));
}

void Db::exec(const std::string& sql, std::string_view doing) {
  const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, nullptr);
  if (rc != SQLITE_OK) fail(rc, doing);
}

std::int64_t Db::queryInt(const std::string& sql, std::string_view doing) {
  Statement s(*this, sql);
  return s.step(doing) ? s.columnInt(0) : 0;
}

std::string Db::queryText(const std::string& sql, std::string_view doing) {
  Statement s(*this, sql);
  return s.step(doing) ? s.columnText(0) : std::string();
}

bool Db::hasTable(std::string_view name, std::string_view schema) {
  Statement s(*this, "SELECT count(*) FROM " + std::string(schema) +
                         ".sqlite_schema WHERE type = 'table' AND name = ?1");
  s.bind(1, name);
  return s.step("looking for the " + std::string(name) + " table") && s.columnInt(0) > 0;
}

std::int64_t Db::lastInsertId() const {
  return sqlite3_last_insert_rowid(db_);
}

std::int64_t Db::changes() const {
  return sqlite3_changes64(db_);
}

void Db::keepWalOnClose() {
  sqlite3_db_config(db_, SQLITE_DBCONFIG_NO_CKPT_ON_CLOSE, 1, nullptr);
}

bool Db::isReadOnly() const {
  return sqlite3_db_readonly(db_, "main") == 1;
}

Statement::Statement(Db& db, const std::string& sql) : db_(&db) {
  const int rc = sqlite3_prepare_v3(db.handle(), sql.c_str(), static_cast<int>(sql.size()),
                                    SQLITE_PREPARE_PERSISTENT, &stmt_, nullptr);
  if (rc != SQLITE_OK) db.fail(rc, "preparing a statement");
}

Statement::~Statement() {
  sqlite3_finalize(stmt_);
}

Statement::Statement(Statement&& o) noexcept : db_(o.db_), stmt_(std::exchange(o.stmt_, nullptr)) {}

namespace {
void check(Db& db, int rc) {
  if (rc != SQLITE_OK) db.fail(rc, "binding a value");
}
}  // namespace

Statement& Statement::bind(int i, double v) {
  check(*db_, sqlite3_bind_double(stmt_, i, v));
  return *this;
}

Statement& Statement::bind(int i, std::int64_t v) {
  check(*db_, sqlite3_bind_int64(stmt_, i, v));
  return *this;
}

Statement& Statement::bind(int i, std::string_view text) {
  check(*db_,
        sqlite3_bind_text64(stmt_, i, text.data(), text.size(), SQLITE_TRANSIENT, SQLITE_UTF8));
  return *this;
}

Statement& Statement::bind(int i, const std::optional<double>& v) {
  return v ? bind(i, *v) : bindNull(i);
}

Statement& Statement::bindNull(int i) {
  check(*db_, sqlite3_bind_null(stmt_, i));
  return *this;
}

bool Statement::step(std::string_view doing) {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  // The statement's error is reported by the connection; reset keeps the statement usable.
  const std::string msg = sqlite3_errmsg(db_->handle());
  sqlite3_reset(stmt_);
  throw DatabaseError(describeSqliteError(db_->path(), rc, doing, msg));
}

void Statement::run(std::string_view doing) {
  while (step(doing)) {
  }
  reset();
}

void Statement::reset() {
  sqlite3_reset(stmt_);
}

bool Statement::isNull(int i) const {
  return sqlite3_column_type(stmt_, i) == SQLITE_NULL;
}

double Statement::columnDouble(int i) const {
  return sqlite3_column_double(stmt_, i);
}

std::optional<double> Statement::columnOptDouble(int i) const {
  if (isNull(i)) return std::nullopt;
  return columnDouble(i);
}

std::int64_t Statement::columnInt(int i) const {
  return sqlite3_column_int64(stmt_, i);
}

std::string Statement::columnText(int i) const {
  const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, i));
  return p != nullptr ? std::string(p, static_cast<std::size_t>(sqlite3_column_bytes(stmt_, i)))
                      : std::string();
}

Transaction::Transaction(Db& db) : db_(db) {
  db_.exec("BEGIN IMMEDIATE", "starting a transaction");
}

Transaction::~Transaction() {
  if (open_) sqlite3_exec(db_.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
}

void Transaction::commit(std::string_view doing) {
  db_.exec("COMMIT", doing);
  open_ = false;
}

}  // namespace balance::data
