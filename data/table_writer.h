#pragma once
// Writes one table to a file, as CSV (RFC 4180: a header row, comma-separated, '.' decimals,
// fields with a comma, quote or line break quoted, empty = missing) or as JSON Lines (one
// object per row, null = missing). Both load without options: pandas.read_csv /
// pandas.read_json(lines=True), R read.csv, MATLAB readtable.
//
// Numbers are written as the shortest text that reads back to the same double (std::to_chars;
// scientific notation below 1 in magnitude, which pandas' default parsers read far more
// accurately), so an exported value equals the stored one bit for bit. Non-finite values are
// "inf", "-inf", "nan" (strings in JSON, which has no such numbers).

#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "data/atomic_file.h"
#include "data/table_sink.h"

namespace balance::data {

enum class TableFormat { Csv, Jsonl };

class TableWriter : public TableSink {
 public:
  // Throws ExportError when the file cannot be created. The table is written under a
  // temporary name and appears under `path` only when close() succeeds (data/atomic_file.h).
  TableWriter(const std::string& path, TableFormat format, std::vector<std::string> columns);
  ~TableWriter() override;
  TableWriter(const TableWriter&) = delete;
  TableWriter& operator=(const TableWriter&) = delete;

  // Cells, in column order.
  using TableSink::integer;
  using TableSink::number;
  void number(double v) override;
  // With `digits` significant digits (printf's %.*g): for tables whose text is older than
  // the shortest form (simulate's time series: 17, which round-trips; frames.csv: 9).
  void number(double v, int digits);
  void integer(std::int64_t v) override;
  void text(std::string_view s) override;
  void missing() override;
  void endRow() override;

  // The cells written since the row began (the row is then empty again), to start later rows
  // with: columns repeated on every sample row are formatted once per trial.
  struct Fragment {
    std::string text;
    std::size_t cells = 0;
  };
  Fragment takeFragment();
  // Starts a row with a fragment.
  void append(const Fragment& f);

  // Flushes, closes and renames into place; throws ExportError on a write error (a full disk).
  void close();
  std::int64_t rows() const { return rows_; }
  const std::string& path() const { return path_; }

 private:
  void separator();
  void raw(std::string_view s) { row_.append(s); }

  std::string path_;
  TableFormat format_;
  std::vector<std::string> columns_;
  std::vector<std::string> json_keys_;  // "\"name\":" per column
  AtomicFile file_;
  std::FILE* f_ = nullptr;
  std::string row_;
  std::size_t column_ = 0;
  std::int64_t rows_ = 0;
};

// Shortest round-trip text of a double ("8e-02", "2.5", "1e-300", "inf").
std::string formatNumber(double v);

}  // namespace balance::data
