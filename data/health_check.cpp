#include "data/health_check.h"

#include <string>

namespace balance::data {

namespace {

constexpr const char* kChecking = "checking the file before writing";

void requireOk(Db& db, const std::string& pragma) {
  Statement q(db, pragma);
  std::string first;
  int problems = 0;
  while (q.step(kChecking)) {
    const std::string line = q.columnText(0);
    if (line == "ok") continue;
    if (problems++ == 0) first = line;
  }
  if (problems > 0) {
    throw DatabaseError(db.path() + ": the database is damaged (" + std::to_string(problems) +
                        (problems == 1 ? " problem" : " problems") + ", the first: " + first +
                        "): nothing was written; run 'balancelab export check' on it and "
                        "restore a copy, or give a new file name");
  }
}

}  // namespace

void checkBeforeWriting(Db& db) {
  const std::int64_t bytes =
      db.queryInt("PRAGMA page_count", kChecking) * db.queryInt("PRAGMA page_size", kChecking);
  if (bytes <= kFullCheckBytes) {
    requireOk(db, "PRAGMA quick_check");
    return;
  }
  Statement tables(db,
                   "SELECT name FROM sqlite_schema WHERE type = 'table' AND name NOT IN "
                   "('samples', 'frames') ORDER BY name");
  while (tables.step(kChecking))
    requireOk(db, "PRAGMA quick_check(\"" + tables.columnText(0) + "\")");
  // The pages an append goes through: each b-tree's rightmost path down to its last leaf.
  db.queryInt("SELECT trial_id FROM samples ORDER BY trial_id DESC, step DESC LIMIT 1", kChecking);
  db.queryInt("SELECT max(frame_id) FROM frames", kChecking);
  db.queryInt("SELECT trial_id FROM frames ORDER BY trial_id DESC, frame_index DESC LIMIT 1",
              kChecking);
}

}  // namespace balance::data
