#include "data/column_table.h"

#include <cmath>
#include <stdexcept>

namespace balance::data {

ColumnTable::ColumnTable(std::string name, std::vector<std::string> columns)
    : name_(std::move(name)), names_(std::move(columns)), columns_(names_.size()) {}

ColumnTable::Column& ColumnTable::next() {
  if (column_ >= columns_.size()) {
    throw std::logic_error(name_ + ": a row has more cells than its " +
                           std::to_string(columns_.size()) + " columns");
  }
  Column& c = columns_[column_++];
  c.integers.push_back(0);
  c.numbers.push_back(std::nan(""));
  c.texts.emplace_back();
  return c;
}

void ColumnTable::number(double v) {
  Column& c = next();
  c.has_number = true;
  c.numbers.back() = v;
}

void ColumnTable::integer(std::int64_t v) {
  Column& c = next();
  c.has_integer = true;
  c.integers.back() = v;
  c.numbers.back() = static_cast<double>(v);
}

void ColumnTable::text(std::string_view s) {
  Column& c = next();
  c.has_text = true;
  c.texts.back() = std::string(s);
}

void ColumnTable::missing() {
  next().has_missing = true;
}

void ColumnTable::endRow() {
  if (column_ != columns_.size()) {
    throw std::logic_error(name_ + ": a row has " + std::to_string(column_) + " cells for " +
                           std::to_string(columns_.size()) + " columns");
  }
  column_ = 0;
  ++rows_;
}

ColumnTable::Kind ColumnTable::kind(std::size_t column) const {
  const Column& c = columns_.at(column);
  if (c.has_text) {
    if (c.has_integer || c.has_number) {
      throw std::logic_error(name_ + ": column '" + names_[column] + "' mixes text and numbers");
    }
    return Kind::Text;
  }
  if (c.has_integer && !c.has_number && !c.has_missing) return Kind::Integer;
  return Kind::Number;
}

std::int64_t ColumnTable::integerAt(std::size_t row, std::size_t column) const {
  return columns_.at(column).integers.at(row);
}

double ColumnTable::numberAt(std::size_t row, std::size_t column) const {
  return columns_.at(column).numbers.at(row);
}

const std::string& ColumnTable::textAt(std::size_t row, std::size_t column) const {
  return columns_.at(column).texts.at(row);
}

int ColumnTable::find(const std::string& name) const {
  for (std::size_t i = 0; i < names_.size(); ++i) {
    if (names_[i] == name) return static_cast<int>(i);
  }
  return -1;
}

TableSink& ColumnTables::open(const std::string& name, std::vector<std::string> columns) {
  tables_.emplace_back(name, std::move(columns));
  return tables_.back();
}

void ColumnTables::close(const std::string&) {}

const ColumnTable& ColumnTables::at(const std::string& name) const {
  for (const ColumnTable& t : tables_) {
    if (t.name() == name) return t;
  }
  throw std::out_of_range("no table '" + name + "'");
}

}  // namespace balance::data
