#pragma once
// A small RFC 4180 reader for the tests: the exported files are read back by a parser that is
// not the writer's code.

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace balance::testing {

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  int column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return static_cast<int>(i);
    }
    throw std::out_of_range("no column " + name);
  }
  const std::string& at(std::size_t row, const std::string& name) const { return rows.at(row).at(column(name)); }
  double number(std::size_t row, const std::string& name) const { return std::stod(at(row, name)); }
};

inline Csv parseCsv(const std::string& text) {
  Csv out;
  std::vector<std::string> row;
  std::string cell;
  bool quoted = false;
  bool first = true;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      row.push_back(cell);
      cell.clear();
    } else if (c == '\n') {
      row.push_back(cell);
      cell.clear();
      if (first) {
        out.header = row;
        first = false;
      } else {
        out.rows.push_back(row);
      }
      row.clear();
    } else {
      cell += c;
    }
  }
  return out;
}

}  // namespace balance::testing
