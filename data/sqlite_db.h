#pragma once
// A thin RAII layer over the SQLite C API: a connection, prepared statements and a
// transaction guard. Every failure throws DatabaseError with one line naming the file, what
// was being done, and what SQLite's result code means for the user (describeSqliteError).
// Internal to data/: nothing outside data/ includes SQLite.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "data/database_error.h"

struct sqlite3;
struct sqlite3_stmt;

namespace balance::data {

// "trial.db: the disk is full (or the database reached its size limit) while committing
// samples; ..." for a SQLite result code.
std::string describeSqliteError(const std::string& path, int rc, std::string_view doing,
                                std::string_view sqlite_message);

class Db {
 public:
  // create: make the file if missing; read_only: SQLITE_OPEN_READONLY; immutable (read-only
  // media): SQLite's immutable=1, no locks, no -shm or -wal files, the file must not change.
  Db(const std::string& path, bool create, bool read_only, bool immutable = false);
  ~Db();
  Db(const Db&) = delete;
  Db& operator=(const Db&) = delete;

  // Runs one or more statements without results.
  void exec(const std::string& sql, std::string_view doing);
  // The first column of the first row of a query (0 / "" when there is no row).
  std::int64_t queryInt(const std::string& sql, std::string_view doing);
  std::string queryText(const std::string& sql, std::string_view doing);
  // Whether the database `schema` ("main", or an attached one's name) has table `name` (a
  // table of a newer schema version than the file's: identifications, reaction_trials).
  bool hasTable(std::string_view name, std::string_view schema = "main");

  std::int64_t lastInsertId() const;
  // Rows changed by the latest INSERT, UPDATE or DELETE.
  std::int64_t changes() const;
  // SQLite opened the file read-only (no write permission), although read-write was asked.
  bool isReadOnly() const;
  // Closing leaves the -wal file as it is (no checkpoint): a reader that had to open
  // read-write changes nothing.
  void keepWalOnClose();
  const std::string& path() const { return path_; }
  sqlite3* handle() { return db_; }

  [[noreturn]] void fail(int rc, std::string_view doing) const;

 private:
  std::string path_;
  sqlite3* db_ = nullptr;
};

class Statement {
 public:
  Statement(Db& db, const std::string& sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  Statement(Statement&& o) noexcept;

  // Parameters are 1-based, as in SQLite.
  Statement& bind(int i, double v);
  Statement& bind(int i, std::int64_t v);
  Statement& bind(int i, int v) { return bind(i, static_cast<std::int64_t>(v)); }
  Statement& bind(int i, std::string_view text);
  Statement& bind(int i, const std::optional<double>& v);
  Statement& bindNull(int i);

  // Advances; true while there is a row. `doing` names the operation in an error.
  bool step(std::string_view doing);
  // Runs a statement without results to completion, then resets it for the next use.
  void run(std::string_view doing);
  void reset();

  // Columns are 0-based, as in SQLite.
  bool isNull(int i) const;
  double columnDouble(int i) const;
  std::optional<double> columnOptDouble(int i) const;
  std::int64_t columnInt(int i) const;
  std::string columnText(int i) const;

 private:
  Db* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

// BEGIN IMMEDIATE on construction, ROLLBACK on destruction unless commit() was called.
class Transaction {
 public:
  explicit Transaction(Db& db);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit(std::string_view doing = "committing");

 private:
  Db& db_;
  bool open_ = true;
};

}  // namespace balance::data
