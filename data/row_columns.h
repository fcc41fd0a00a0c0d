#pragma once
// A stored table's columns declared once, as the database names them and where each lands in
// its row struct: the reader builds its SELECT and fills rows from the list (sessions,
// trials, events, frames), the export writes its header and cells from the same list
// (events, frames; the trials' condition columns by name).

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>

namespace balance::data {

template <typename Row>
struct RowColumn {
  std::string_view name;  // SQL column, and the export's header
  std::variant<std::int64_t Row::*, std::optional<std::int64_t> Row::*, int Row::*, double Row::*,
               std::optional<double> Row::*, std::string Row::*, std::optional<std::string> Row::*,
               bool Row::*>
      field;
  bool exported = true;  // false: the table's own row id, which the export leaves out
};

// Calls f(v) with the field `c` names in `row`, as a reference of its own type (one of the
// variant's: const for a const row). The one dispatch over a field's type that the reader
// (reading a column into its field), the export (writing a cell) and insertRow (binding a
// parameter) each give their own f.
template <typename Row, typename F>
void visitField(Row& row, const RowColumn<std::remove_const_t<Row>>& c, F&& f) {
  std::visit([&](auto field) { f(row.*field); }, c.field);
}

// "a, b, c" for a SELECT.
template <typename Row>
std::string selectList(std::span<const RowColumn<Row>> columns) {
  std::string s;
  for (const auto& c : columns) s += (s.empty() ? "" : ", ") + std::string(c.name);
  return s;
}

// The column named `name`, or nullptr.
template <typename Row>
const RowColumn<Row>* findColumn(std::span<const RowColumn<Row>> columns, std::string_view name) {
  for (const auto& c : columns) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

}  // namespace balance::data
