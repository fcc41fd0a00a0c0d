#include "data/table_writer.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>

namespace balance::data {

namespace {

constexpr std::size_t kFileBuffer = 1 << 20;

bool needsQuotes(std::string_view s) {
  return s.find_first_of(",\"\r\n") != std::string_view::npos ||
         (!s.empty() && (s.front() == ' ' || s.back() == ' '));
}

void appendJsonString(std::string& out, std::string_view s) {
  out += '"';
  for (const char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof(buf), "\\u%04x", static_cast<unsigned>(c));
          out += buf;
        } else {
          out += c;
        }
    }
  }
  out += '"';
}

}  // namespace

// Shortest round-trip text; below 1 in magnitude in scientific notation. Both read back
// exactly with a correctly rounding parser, but pandas' default parsers (read_csv's xstrtod,
// read_json's ujson) count a fraction's leading zeros against their digit budget: fixed
// notation cost up to ~7000 units in the last place there (1e-12 relative), scientific
// notation at most a few (tests/app/pandas_load.py).
char* writeNumber(char* first, char* last, double v) {
  if (v != 0.0 && std::abs(v) < 1.0) {
    return std::to_chars(first, last, v, std::chars_format::scientific).ptr;
  }
  return std::to_chars(first, last, v).ptr;
}

std::string formatNumber(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  return std::string(buf, writeNumber(buf, buf + sizeof(buf), v));
}

TableWriter::TableWriter(const std::string& path, TableFormat format,
                         std::vector<std::string> columns)
    : path_(path), format_(format), columns_(std::move(columns)), file_(path), f_(file_.file()) {
  std::setvbuf(f_, nullptr, _IOFBF, kFileBuffer);
  if (format_ == TableFormat::Csv) {
    for (const std::string& c : columns_) {
      separator();
      raw(c);
    }
    row_ += '\n';
    std::fwrite(row_.data(), 1, row_.size(), f_);
    row_.clear();
    column_ = 0;
  } else {
    for (const std::string& c : columns_) {
      std::string k;
      appendJsonString(k, c);
      json_keys_.push_back(k + ":");
    }
  }
}

TableWriter::~TableWriter() = default;  // not closed: file_ removes the partial file

void TableWriter::separator() {
  if (format_ == TableFormat::Csv) {
    if (column_ > 0) row_ += ',';
  } else {
    row_ += column_ == 0 ? '{' : ',';
    if (column_ < json_keys_.size()) row_ += json_keys_[column_];
  }
  ++column_;
}

void TableWriter::number(double v) {
  separator();
  if (std::isfinite(v)) {
    char buf[32];
    row_.append(buf, writeNumber(buf, buf + sizeof(buf), v));
  } else if (format_ == TableFormat::Jsonl) {
    row_ += '"' + formatNumber(v) + '"';
  } else {
    row_ += formatNumber(v);
  }
}

void TableWriter::number(double v, int digits) {
  if (!std::isfinite(v) && format_ == TableFormat::Jsonl) {
    number(v);
    return;
  }
  separator();
  char buf[40];
  const int n = std::snprintf(buf, sizeof(buf), "%.*g", digits, v);
  row_.append(buf, static_cast<std::size_t>(std::clamp(n, 0, static_cast<int>(sizeof(buf)) - 1)));
}

void TableWriter::integer(std::int64_t v) {
  separator();
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  row_.append(buf, r.ptr);
}

void TableWriter::text(std::string_view s) {
  separator();
  if (format_ == TableFormat::Jsonl) {
    appendJsonString(row_, s);
  } else if (needsQuotes(s)) {
    row_ += '"';
    for (const char c : s) {
      if (c == '"') row_ += '"';
      row_ += c;
    }
    row_ += '"';
  } else {
    row_.append(s);
  }
}

void TableWriter::missing() {
  separator();
  if (format_ == TableFormat::Jsonl) row_ += "null";
}

void TableWriter::endRow() {
  if (column_ != columns_.size()) {
    throw std::logic_error(path_ + ": a row has " + std::to_string(column_) + " cells for " +
                           std::to_string(columns_.size()) + " columns");
  }
  if (format_ == TableFormat::Jsonl) row_ += '}';
  row_ += '\n';
  std::fwrite(row_.data(), 1, row_.size(), f_);
  row_.clear();
  column_ = 0;
  ++rows_;
}

TableWriter::Fragment TableWriter::takeFragment() {
  Fragment f{row_, column_};
  row_.clear();
  column_ = 0;
  return f;
}

void TableWriter::append(const Fragment& f) {
  row_ = f.text;
  column_ = f.cells;
}

void TableWriter::close() {
  f_ = nullptr;
  file_.commit();
}

}  // namespace balance::data
