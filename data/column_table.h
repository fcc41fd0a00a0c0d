#pragma once
// A table kept in memory as typed columns, for the formats that write a whole table at once
// (HDF5 compound datasets, MAT struct arrays). Each column's type is that of its cells:
// integers, numbers (a column of integers and numbers is numbers) or text. A missing cell is
// NaN in a number column, "" in a text column, and turns an integer column into numbers (as
// pandas reads an integer column with an empty cell): an int64 column never holds a made-up
// value. A column with no cells at all is numbers.

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "data/table_sink.h"

namespace balance::data {

class ColumnTable : public TableSink {
 public:
  enum class Kind { Integer, Number, Text };

  ColumnTable(std::string name, std::vector<std::string> columns);

  using TableSink::integer;
  using TableSink::number;
  void number(double v) override;
  void integer(std::int64_t v) override;
  void text(std::string_view s) override;
  void missing() override;
  void endRow() override;

  const std::string& name() const { return name_; }
  const std::vector<std::string>& columns() const { return names_; }
  std::size_t rows() const { return rows_; }
  Kind kind(std::size_t column) const;
  // Cell (row, column): integers of an Integer column, numbers (an integer column read as
  // numbers gives the integer's value) of an Integer or Number column, text of a Text column.
  std::int64_t integerAt(std::size_t row, std::size_t column) const;
  double numberAt(std::size_t row, std::size_t column) const;
  const std::string& textAt(std::size_t row, std::size_t column) const;
  // The column named `name`, or -1.
  int find(const std::string& name) const;

 private:
  struct Column {
    bool has_integer = false, has_number = false, has_text = false, has_missing = false;
    // One cell per row; a cell is kept in the vector of its own type (others hold a default).
    std::vector<std::int64_t> integers;
    std::vector<double> numbers;
    std::vector<std::string> texts;
  };
  Column& next();

  std::string name_;
  std::vector<std::string> names_;
  std::vector<Column> columns_;
  std::size_t column_ = 0;
  std::size_t rows_ = 0;
};

// Tables kept in memory, in the order they were opened.
class ColumnTables : public TableDestination {
 public:
  TableSink& open(const std::string& name, std::vector<std::string> columns) override;
  void close(const std::string& name) override;
  const std::deque<ColumnTable>& tables() const { return tables_; }
  // The table named `name`; throws std::out_of_range.
  const ColumnTable& at(const std::string& name) const;

 private:
  std::deque<ColumnTable> tables_;  // a deque: open() hands out references that must last
};

}  // namespace balance::data
