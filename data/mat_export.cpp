#include "data/mat_export.h"

#include <matio.h>

#include <cstdio>
#include <limits>
#include <memory>
#include <string_view>

#include "data/column_table.h"
#include "data/export_tables.h"
#include "data/file_export_info.h"
#include "data/sample_columns.h"

namespace balance::data {

namespace {

// The MAT 5 format's limit on one variable (its sizes are 32-bit), with room for headers.
constexpr double kMaxVariableBytes = 2.0e9;

struct VarFree {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using Var = std::unique_ptr<matvar_t, VarFree>;

bool ascii(const std::string& s) {
  for (const unsigned char c : s) {
    if (c >= 0x80) return false;
  }
  return true;
}

// UTF-8 to UTF-16 code units (MATLAB's char); an invalid byte becomes U+FFFD.
std::vector<std::uint16_t> utf16(const std::string& s) {
  std::vector<std::uint16_t> out;
  for (std::size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    const int n = b < 0x80 ? 1 : (b >> 5) == 6 ? 2 : (b >> 4) == 14 ? 3 : (b >> 3) == 30 ? 4 : 0;
    std::uint32_t cp = n == 1 ? b : n == 2 ? b & 0x1F : n == 3 ? b & 0x0F : b & 0x07;
    bool ok = n > 0 && i + static_cast<std::size_t>(n) <= s.size();
    for (int k = 1; ok && k < n; ++k) {
      const auto c = static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]);
      ok = (c >> 6) == 2;
      cp = (cp << 6) | (c & 0x3F);
    }
    if (!ok) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    if (cp >= 0x10000) {
      cp -= 0x10000;
      out.push_back(static_cast<std::uint16_t>(0xD800 + (cp >> 10)));
      out.push_back(static_cast<std::uint16_t>(0xDC00 + (cp & 0x3FF)));
    } else {
      out.push_back(static_cast<std::uint16_t>(cp));
    }
    i += static_cast<std::size_t>(n);
  }
  return out;
}

Var check(matvar_t* v, const std::string& path) {
  if (v == nullptr) throw ExportError("writing '" + path + "' failed (matio: out of memory)");
  return Var(v);
}

// A 1 x n char array (0 x 0 when empty): 8-bit when ASCII, UTF-16 otherwise. ASCII goes as
// miUTF8 (the same bytes): matio 1.5.23 sizes an miUINT8 char array inside a compressed
// struct as if it were UTF-16, and Octave's load then stops ("invalid element type").
Var charVar(const std::string& s, const std::string& path) {
  if (ascii(s)) {
    size_t dims[2] = {s.empty() ? 0u : 1u, s.size()};
    return check(
        Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UTF8, 2, dims, const_cast<char*>(s.data()), 0),
        path);
  }
  std::vector<std::uint16_t> u = utf16(s);
  size_t dims[2] = {1, u.size()};
  return check(Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UINT16, 2, dims, u.data(), 0), path);
}

Var doubleVar(double v, const std::string& path) {
  size_t dims[2] = {1, 1};
  return check(Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, &v, 0), path);
}

Var int64Var(std::int64_t v, const std::string& path) {
  size_t dims[2] = {1, 1};
  return check(Mat_VarCreate(nullptr, MAT_C_INT64, MAT_T_INT64, 2, dims, &v, 0), path);
}

// Cell (r, c) of a table as a MATLAB value of its column's type.
Var cellVar(const ColumnTable& t, std::size_t r, std::size_t c, const std::string& path) {
  switch (t.kind(c)) {
    case ColumnTable::Kind::Text:
      return charVar(t.textAt(r, c), path);
    case ColumnTable::Kind::Integer:
      return int64Var(t.integerAt(r, c), path);
    case ColumnTable::Kind::Number:
      break;
  }
  return doubleVar(t.numberAt(r, c), path);
}

std::vector<const char*> fieldList(const std::vector<std::string>& names) {
  std::vector<const char*> f;
  for (const std::string& n : names) f.push_back(n.c_str());
  f.push_back(nullptr);
  return f;
}

class MatFile {
 public:
  MatFile(const std::string& final_path, const std::string& temp_path) : path_(final_path) {
    mat_ = Mat_CreateVer(temp_path.c_str(), nullptr, MAT_FT_MAT5);
    if (mat_ == nullptr) throw ExportError("cannot write '" + path_ + "' (matio)");
  }
  ~MatFile() {
    if (mat_ != nullptr) Mat_Close(mat_);
  }
  MatFile(const MatFile&) = delete;
  MatFile& operator=(const MatFile&) = delete;

  const std::string& path() const { return path_; }
  std::size_t written() const { return written_; }
  void write(const Var& v) {
    ++written_;
    if (Mat_VarWrite(mat_, v.get(), MAT_COMPRESSION_ZLIB) != 0) {
      throw ExportError("writing '" + path_ + "' failed (matio: variable " +
                        std::string(v->name ? v->name : "?") + "; disk full?)");
    }
  }
  void close() {
    const int r = Mat_Close(mat_);
    mat_ = nullptr;
    if (r != 0) throw ExportError("writing '" + path_ + "' failed (matio: closing; disk full?)");
  }

 private:
  std::string path_;
  mat_t* mat_ = nullptr;
  std::size_t written_ = 0;
};

// matio 1.5.23 does not report a failed write (a full disk, a file-size limit): the file
// comes out short. So the file is walked after closing: the 128-byte header, then one tagged
// element per variable, which must end exactly at the end of the file.
void verifyMat5(const std::string& temp, const std::string& path, std::size_t variables) {
  std::FILE* f = std::fopen(temp.c_str(), "rb");
  if (f == nullptr) throw ExportError("writing '" + path + "' failed (it cannot be read back)");
  std::fseek(f, 0, SEEK_END);
  const long size = std::ftell(f);
  long pos = 128;
  std::size_t n = 0;
  while (pos < size) {
    std::uint32_t tag[2] = {0, 0};
    if (std::fseek(f, pos, SEEK_SET) != 0 || std::fread(tag, 4, 2, f) != 2) break;
    const long bytes = static_cast<long>(tag[1]);
    pos += 8 + (tag[0] == 15 ? bytes : (bytes + 7) / 8 * 8);  // 15: miCOMPRESSED, unpadded
    ++n;
  }
  std::fclose(f);
  if (pos != size || n != variables) {
    throw ExportError(
        "writing '" + path + "' failed (the file came out short: " + std::to_string(size) +
        " bytes; disk full or a file-size limit?): " + "nothing was left under that name");
  }
}

// Tables stored as one struct of N x 1 columns rather than a struct array: frames.csv has a
// row per displayed frame (216,000 in an hour at 60 Hz), and a struct array spends a MATLAB
// value of its own on every cell.
constexpr std::string_view kColumnTables[] = {"frames"};

// A table as one 1 x 1 struct of N x 1 columns (double, int64; text as a cell of char).
Var columnsVar(const ColumnTable& t, const std::string& path) {
  const std::vector<const char*> fields = fieldList(t.columns());
  size_t one[2] = {1, 1};
  Var v = check(Mat_VarCreateStruct2(t.name().c_str(), 2, one, fields.data()), path);
  const std::size_t n = t.rows();
  for (std::size_t c = 0; c < t.columns().size(); ++c) {
    size_t dims[2] = {n, 1};
    Var col;
    switch (t.kind(c)) {
      case ColumnTable::Kind::Integer: {
        std::vector<std::int64_t> x(n);
        for (std::size_t r = 0; r < n; ++r) x[r] = t.integerAt(r, c);
        col = check(Mat_VarCreate(nullptr, MAT_C_INT64, MAT_T_INT64, 2, dims, x.data(), 0), path);
        break;
      }
      case ColumnTable::Kind::Number: {
        std::vector<double> x(n);
        for (std::size_t r = 0; r < n; ++r) x[r] = t.numberAt(r, c);
        col = check(Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, x.data(), 0), path);
        break;
      }
      case ColumnTable::Kind::Text:
        col = check(Mat_VarCreate(nullptr, MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0), path);
        for (std::size_t r = 0; r < n; ++r) {
          Mat_VarSetCell(col.get(), static_cast<int>(r), charVar(t.textAt(r, c), path).release());
        }
        break;
    }
    Mat_VarSetStructFieldByIndex(v.get(), c, 0, col.release());
  }
  return v;
}

// A table as a 1 x rows struct array named after it (or columns, kColumnTables).
Var tableVar(const ColumnTable& t, const std::string& path) {
  for (const std::string_view name : kColumnTables) {
    if (t.name() == name) return columnsVar(t, path);
  }
  const std::vector<const char*> fields = fieldList(t.columns());
  size_t dims[2] = {1, t.rows()};
  Var v = check(Mat_VarCreateStruct2(t.name().c_str(), 2, dims, fields.data()), path);
  for (std::size_t r = 0; r < t.rows(); ++r) {
    for (std::size_t c = 0; c < t.columns().size(); ++c) {
      Mat_VarSetStructFieldByIndex(v.get(), c, r, cellVar(t, r, c, path).release());
    }
  }
  return v;
}

// A trial's samples, buffered whole (MAT 5 writes a variable at once).
struct TrialColumns {
  std::vector<SampleColumn> columns;
  std::vector<std::int64_t> steps;
  std::vector<std::vector<double>> values;  // per column; the step column's stays empty
};

Var trialVar(const std::string& name, TrialColumns& d, const ColumnTable& trials, std::size_t row,
             const std::string& path) {
  std::vector<std::string> names;
  for (const SampleColumn& c : d.columns) names.push_back(c.name);
  names.emplace_back("units");
  for (const std::string& c : trials.columns()) {
    for (const std::string& n : names) {
      if (n == c) throw std::logic_error("trial field '" + c + "' is both a column and metadata");
    }
    names.push_back(c);
  }
  const std::vector<const char*> fields = fieldList(names);
  size_t one[2] = {1, 1};
  Var v = check(Mat_VarCreateStruct2(name.c_str(), 2, one, fields.data()), path);
  std::vector<std::string> column_names;
  for (const SampleColumn& c : d.columns) column_names.push_back(c.name);
  const std::vector<const char*> unit_fields = fieldList(column_names);
  Var units = check(Mat_VarCreateStruct2(nullptr, 2, one, unit_fields.data()), path);
  std::size_t f = 0;
  for (std::size_t c = 0; c < d.columns.size(); ++c, ++f) {
    size_t dims[2] = {d.steps.size(), 1};
    matvar_t* col = d.columns[c].source == SampleColumn::Source::Step
                        ? Mat_VarCreate(nullptr, MAT_C_INT64, MAT_T_INT64, 2, dims, d.steps.data(),
                                        MAT_F_DONT_COPY_DATA)
                        : Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                                        d.values[c].data(), MAT_F_DONT_COPY_DATA);
    Mat_VarSetStructFieldByIndex(v.get(), f, 0, check(col, path).release());
    Mat_VarSetStructFieldByIndex(units.get(), c, 0, charVar(d.columns[c].unit, path).release());
  }
  Mat_VarSetStructFieldByIndex(v.get(), f++, 0, units.release());
  for (std::size_t c = 0; c < trials.columns().size(); ++c, ++f) {
    Mat_VarSetStructFieldByIndex(v.get(), f, 0, cellVar(trials, row, c, path).release());
  }
  return v;
}

}  // namespace

ExportReport exportMat(TrialReader& reader, const std::string& db_path,
                       const FileExportOptions& o) {
  AtomicFile out(o.path);
  const std::string temp = out.handOverPath();
  MatFile mat(o.path, temp);
  FileExportPass pass(reader, o);
  const ExportPlan& plan = pass.plan();

  // One trial in memory at a time: its samples, then its struct (with its trials row, its
  // summary then known), written before the next trial is read.
  for (const TrialRecord& t : plan.trials) {
    const double bytes = static_cast<double>(t.n_samples.value_or(0)) * 17 * 8;
    if (bytes > kMaxVariableBytes) {
      throw ExportError("trial " + std::to_string(t.id) + " has " + std::to_string(*t.n_samples) +
                        " samples, more than a MAT 5 variable holds (2 GB): export it with "
                        "--format hdf5");
    }
    TrialColumns d;
    d.columns = sampleColumnsOf(t);
    d.values.resize(d.columns.size());
    const TrialSummary& sum = pass.readSamples(t, [&](const StoredSample& s) {
      d.steps.push_back(s.step);
      for (std::size_t c = 1; c < d.columns.size(); ++c) {
        d.values[c].push_back(sampleValue(s, d.columns[c]));
      }
    });
    ExportPlan one = plan;
    one.trials = {t};
    ColumnTables row;
    writeTrialsTable(one, {sum}, row);
    mat.write(trialVar("trial_" + std::to_string(t.id), d, row.at("trials"), 0, o.path));
  }
  const std::string exported = pass.writeTables();
  for (const ColumnTable& t : pass.tables().tables()) mat.write(tableVar(t, o.path));

  const char* info_fields[] = {"format",         "format_version", "database",
                               "schema_version", "exported_utc",   nullptr};
  size_t one[2] = {1, 1};
  Var info = check(Mat_VarCreateStruct2("export_info", 2, one, info_fields), o.path);
  const FileExportInfo fields{.database = db_path, .exported_utc = exported};
  Mat_VarSetStructFieldByIndex(info.get(), 0, 0, charVar(fields.format, o.path).release());
  Mat_VarSetStructFieldByIndex(info.get(), 1, 0, int64Var(fields.format_version, o.path).release());
  Mat_VarSetStructFieldByIndex(info.get(), 2, 0, charVar(fields.database, o.path).release());
  Mat_VarSetStructFieldByIndex(info.get(), 3, 0, int64Var(fields.schema_version, o.path).release());
  Mat_VarSetStructFieldByIndex(info.get(), 4, 0, charVar(fields.exported_utc, o.path).release());
  mat.write(info);
  mat.close();
  verifyMat5(temp, o.path, mat.written());
  out.commit();
  return pass.report();
}

}  // namespace balance::data
