#pragma once
// One INSERT of a row struct through its column list (data/row_columns.h): the columns'
// names, in order, with the table's own row id (exported = false) left for SQLite to assign.
// Used by the tables whose rows are written whole (identifications, reaction_trials).

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>

#include "data/row_columns.h"
#include "data/sqlite_db.h"

namespace balance::data {

// Inserts `row` into `table`; returns the new row id. Throws DatabaseError naming `what`.
template <typename Row>
std::int64_t insertRow(Db& db, std::string_view table, std::span<const RowColumn<Row>> columns,
                       const Row& row, const char* what) {
  std::string names, params;
  int n = 0;
  for (const auto& c : columns) {
    if (!c.exported) continue;
    names += (n ? ", " : "") + std::string(c.name);
    params += (n ? ", ?" : "?") + std::to_string(n + 1);
    ++n;
  }
  Statement q(db, "INSERT INTO " + std::string(table) + " (" + names + ") VALUES (" + params + ")");
  int i = 1;
  for (const auto& c : columns) {
    if (!c.exported) continue;
    visitField(row, c, [&](const auto& v) {
      using T = std::remove_cvref_t<decltype(v)>;
      if constexpr (std::is_same_v<T, std::optional<std::int64_t>> ||
                    std::is_same_v<T, std::optional<double>>) {
        if (v) {
          q.bind(i, *v);
        } else {
          q.bindNull(i);
        }
      } else if constexpr (std::is_same_v<T, std::optional<std::string>>) {
        if (v) {
          q.bind(i, std::string_view(*v));
        } else {
          q.bindNull(i);
        }
      } else if constexpr (std::is_same_v<T, std::string>) {
        q.bind(i, std::string_view(v));
      } else if constexpr (std::is_same_v<T, bool>) {
        q.bind(i, static_cast<std::int64_t>(v ? 1 : 0));
      } else if constexpr (std::is_same_v<T, int>) {
        q.bind(i, static_cast<std::int64_t>(v));
      } else {
        q.bind(i, v);
      }
    });
    ++i;
  }
  q.run(what);
  return db.queryInt("SELECT last_insert_rowid()", what);
}

}  // namespace balance::data
