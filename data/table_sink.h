#pragma once
// One table of an export, cell by cell in column order, whatever the file: a CSV or JSON Lines
// file (data/table_writer.h) or columns kept in memory for one HDF5 or MAT file
// (data/column_table.h). The exporter writes every table through this interface
// (data/export_tables.h), so a table added there lands in every format.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace balance::data {

class TableSink {
 public:
  virtual ~TableSink() = default;

  virtual void number(double v) = 0;
  virtual void integer(std::int64_t v) = 0;
  virtual void text(std::string_view s) = 0;
  virtual void missing() = 0;
  // Throws std::logic_error when the row has not one cell per column.
  virtual void endRow() = 0;

  void number(const std::optional<double>& v) {
    if (v) {
      number(*v);
    } else {
      missing();
    }
  }
  void integer(const std::optional<std::int64_t>& v) {
    if (v) {
      integer(*v);
    } else {
      missing();
    }
  }
  void textOrMissing(const std::optional<std::string>& s) {
    if (s) {
      text(*s);
    } else {
      missing();
    }
  }
};

// Where an export's tables go: one file each (CSV, JSON Lines), or one file for all of them
// (HDF5, MAT). open() starts a table; the sink stays valid until close(name).
class TableDestination {
 public:
  virtual ~TableDestination() = default;
  virtual TableSink& open(const std::string& name, std::vector<std::string> columns) = 0;
  // Throws ExportError when the table cannot be written (a full disk).
  virtual void close(const std::string& name) = 0;
};

}  // namespace balance::data
