#include "data/hdf5_export.h"

#include <hdf5.h>

#include <algorithm>
#include <cstring>

#include "data/column_table.h"
#include "data/export_tables.h"
#include "data/sample_columns.h"

namespace balance::data {

namespace {

// Rows per chunk of a sample dataset: 512 KiB of doubles, large enough for deflate to work
// well and for a reader to fetch a column in few reads.
constexpr hsize_t kSampleChunk = 65536;
constexpr hsize_t kTableChunk = 4096;

class Writer;

// What failed, raised only when it did (the message costs nothing otherwise).
struct Failure {
  const Writer* writer;
  std::string doing;
  [[noreturn]] void raise() const;
};

// An HDF5 handle closed by its own close function.
class Handle {
 public:
  Handle(hid_t id, herr_t (*closer)(hid_t), const std::string& what) : id_(id), close_(closer) {
    if (id_ < 0) throw ExportError(what);
  }
  Handle(hid_t id, herr_t (*closer)(hid_t), const Failure& f) : id_(id), close_(closer) {
    if (id_ < 0) f.raise();
  }
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  operator hid_t() const { return id_; }
  // Closes now; the close's own result (HDF5 writes what it cached at close).
  herr_t close() {
    const herr_t r = id_ >= 0 ? close_(id_) : 0;
    id_ = -1;
    return r;
  }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

// The file being written (its temporary name: AtomicFile removes it when the export fails).
class Writer {
 public:
  Writer(const std::string& final_path, const std::string& temp_path)
      : path_(final_path),
        file_(H5Fcreate(temp_path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose,
              message("cannot create the file")),
        text_(H5Tcopy(H5T_C_S1), H5Tclose, message("string type")) {
    check(H5Tset_size(text_, H5T_VARIABLE), "string type");
    check(H5Tset_cset(text_, H5T_CSET_UTF8), "string type");
  }

  hid_t file() const { return file_; }
  hid_t textType() const { return text_; }
  // Writes everything out (every object in the file closed before), then closes the file.
  void close() {
    check(H5Fflush(file_, H5F_SCOPE_GLOBAL), "writing the file");
    check(file_.close(), "closing the file");
  }

  std::string message(const std::string& doing) const {
    return "writing '" + path_ + "' failed (HDF5: " + doing + "; disk full?)";
  }
  Failure fail(const std::string& doing) const { return {this, doing}; }
  void check(herr_t r, const std::string& doing) const {
    if (r < 0) fail(doing).raise();
  }

  void textAttribute(hid_t loc, const std::string& name, const std::string& value) {
    Handle space(H5Screate(H5S_SCALAR), H5Sclose, fail("attribute " + name));
    Handle a(H5Acreate2(loc, name.c_str(), text_, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
             fail("attribute " + name));
    const char* p = value.c_str();
    check(H5Awrite(a, text_, &p), "attribute " + name);
  }
  template <typename T>
  void scalarAttribute(hid_t loc, const std::string& name, hid_t type, T value) {
    Handle space(H5Screate(H5S_SCALAR), H5Sclose, fail("attribute " + name));
    Handle a(H5Acreate2(loc, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
             fail("attribute " + name));
    check(H5Awrite(a, type, &value), "attribute " + name);
  }

 private:
  std::string path_;
  Handle file_;
  Handle text_;
};

void Failure::raise() const {
  throw ExportError(writer->message(doing));
}

// One growing 1-D dataset of a trial's samples, written a chunk at a time.
class SampleDataset {
 public:
  SampleDataset(Writer& w, hid_t group, const SampleColumn& c, hsize_t chunk)
      : w_(w),
        column_(c),
        integer_(c.source == SampleColumn::Source::Step),
        set_(create(w, group, c, chunk, integer_)) {
    w.textAttribute(set_, "unit", c.unit);
    buffer_.reserve(chunk);
  }

  void add(const StoredSample& s) {
    if (integer_) {
      steps_.push_back(s.step);
    } else {
      buffer_.push_back(sampleValue(s, column_));
    }
  }
  std::size_t buffered() const { return integer_ ? steps_.size() : buffer_.size(); }

  void flush() {
    const hsize_t n = buffered();
    if (n == 0) return;
    const hsize_t size = written_ + n;
    w_.check(H5Dset_extent(set_, &size), "extending " + column_.name);
    Handle file_space(H5Dget_space(set_), H5Sclose, w_.fail(column_.name));
    w_.check(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, &written_, nullptr, &n, nullptr),
             column_.name);
    Handle mem(H5Screate_simple(1, &n, nullptr), H5Sclose, w_.fail(column_.name));
    const herr_t r =
        integer_ ? H5Dwrite(set_, H5T_NATIVE_INT64, mem, file_space, H5P_DEFAULT, steps_.data())
                 : H5Dwrite(set_, H5T_NATIVE_DOUBLE, mem, file_space, H5P_DEFAULT, buffer_.data());
    w_.check(r, "writing " + column_.name);
    written_ = size;
    buffer_.clear();
    steps_.clear();
  }

 private:
  static Handle create(Writer& w, hid_t group, const SampleColumn& c, hsize_t chunk, bool integer) {
    const hsize_t zero = 0, unlimited = H5S_UNLIMITED;
    Handle space(H5Screate_simple(1, &zero, &unlimited), H5Sclose, w.fail(c.name));
    Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, w.fail(c.name));
    w.check(H5Pset_chunk(dcpl, 1, &chunk), c.name);
    w.check(H5Pset_shuffle(dcpl), c.name);
    w.check(H5Pset_deflate(dcpl, kHdf5Deflate), c.name);
    return Handle(H5Dcreate2(group, c.name.c_str(), integer ? H5T_STD_I64LE : H5T_IEEE_F64LE, space,
                             H5P_DEFAULT, dcpl, H5P_DEFAULT),
                  H5Dclose, w.fail("creating " + c.name));
  }

  Writer& w_;
  SampleColumn column_;
  bool integer_;
  Handle set_;
  hsize_t written_ = 0;
  std::vector<double> buffer_;
  std::vector<std::int64_t> steps_;
};

std::string groupName(std::int64_t trial_id) {
  return "trial_" + std::to_string(trial_id);
}

// A table as a 1-D compound dataset: one member per column, in column order.
void writeTable(Writer& w, const ColumnTable& t) {
  const std::size_t nc = t.columns().size();
  std::vector<std::size_t> offset(nc);
  std::vector<ColumnTable::Kind> kind(nc);
  std::size_t size = 0;
  for (std::size_t c = 0; c < nc; ++c) {
    kind[c] = t.kind(c);
    offset[c] = size;
    size += kind[c] == ColumnTable::Kind::Text ? sizeof(const char*) : 8;
  }
  Handle type(H5Tcreate(H5T_COMPOUND, size), H5Tclose, w.fail("table " + t.name()));
  for (std::size_t c = 0; c < nc; ++c) {
    const hid_t member = kind[c] == ColumnTable::Kind::Text      ? w.textType()
                         : kind[c] == ColumnTable::Kind::Integer ? H5T_NATIVE_INT64
                                                                 : H5T_NATIVE_DOUBLE;
    w.check(H5Tinsert(type, t.columns()[c].c_str(), offset[c], member), "table " + t.name());
  }
  std::vector<unsigned char> rows(std::max<std::size_t>(1, t.rows() * size));
  for (std::size_t r = 0; r < t.rows(); ++r) {
    unsigned char* row = rows.data() + r * size;
    for (std::size_t c = 0; c < nc; ++c) {
      if (kind[c] == ColumnTable::Kind::Text) {
        const char* p = t.textAt(r, c).c_str();
        std::memcpy(row + offset[c], &p, sizeof p);
      } else if (kind[c] == ColumnTable::Kind::Integer) {
        const std::int64_t v = t.integerAt(r, c);
        std::memcpy(row + offset[c], &v, sizeof v);
      } else {
        const double v = t.numberAt(r, c);
        std::memcpy(row + offset[c], &v, sizeof v);
      }
    }
  }
  const hsize_t n = t.rows(), unlimited = H5S_UNLIMITED;
  const hsize_t chunk = std::clamp<hsize_t>(n, 1, kTableChunk);
  Handle space(H5Screate_simple(1, &n, &unlimited), H5Sclose, w.fail("table " + t.name()));
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, w.fail("table " + t.name()));
  w.check(H5Pset_chunk(dcpl, 1, &chunk), "table " + t.name());
  w.check(H5Pset_deflate(dcpl, 6), "table " + t.name());
  Handle set(H5Dcreate2(w.file(), t.name().c_str(), type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT),
             H5Dclose, w.fail("creating table " + t.name()));
  if (n > 0) {
    w.check(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, rows.data()),
            "writing table " + t.name());
  }
}

// Row `r` of a table as attributes of `loc` (one per column, its type the column's).
void writeRowAttributes(Writer& w, hid_t loc, const ColumnTable& t, std::size_t r) {
  for (std::size_t c = 0; c < t.columns().size(); ++c) {
    const std::string& name = t.columns()[c];
    switch (t.kind(c)) {
      case ColumnTable::Kind::Text:
        w.textAttribute(loc, name, t.textAt(r, c));
        break;
      case ColumnTable::Kind::Integer:
        w.scalarAttribute(loc, name, H5T_NATIVE_INT64, t.integerAt(r, c));
        break;
      case ColumnTable::Kind::Number:
        w.scalarAttribute(loc, name, H5T_NATIVE_DOUBLE, t.numberAt(r, c));
        break;
    }
  }
}

}  // namespace

ExportReport exportHdf5(TrialReader& reader, const std::string& db_path,
                        const FileExportOptions& o) {
  // HDF5 1.10 leaves a file whose close failed (a full disk, a file-size limit) half-closed,
  // and its library shutdown at exit then crashes on it: that shutdown is skipped (the
  // process's memory goes back to the kernel at exit anyway). Called before any other HDF5
  // function, as it must be; later calls fail harmlessly.
  H5dont_atexit();
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors become ExportError, not stderr text
  AtomicFile out(o.path);
  Writer w(o.path, out.handOverPath());
  ExportReport report;
  reader.beginSnapshot();
  const ExportPlan plan = planExport(reader, o.selection);

  std::vector<TrialSummary> summaries;
  std::int64_t done = 0;
  for (const TrialRecord& t : plan.trials) {
    Handle group(
        H5Gcreate2(w.file(), groupName(t.id).c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
        H5Gclose, w.fail("creating group " + groupName(t.id)));
    const hsize_t chunk =
        std::clamp<hsize_t>(static_cast<hsize_t>(t.n_samples.value_or(0)), 1024, kSampleChunk);
    std::vector<SampleDataset> sets;
    sets.reserve(17);
    for (const SampleColumn& c : sampleColumnsOf(t)) sets.emplace_back(w, group, c, chunk);
    TrialSummary sum;
    reader.forEachSample(t.id, [&](const StoredSample& s) {
      for (SampleDataset& d : sets) d.add(s);
      if (sets.front().buffered() == chunk) {
        for (SampleDataset& d : sets) d.flush();
      }
      sum.add(s);
      if (o.progress && ++done % kProgressEvery == 0) o.progress(done, plan.planned_samples);
    });
    for (SampleDataset& d : sets) d.flush();
    summaries.push_back(sum);
    report.samples += sum.samples;
  }

  ColumnTables tables;
  const TablesWritten n = writeTables(reader, plan, summaries, tables, true);
  const std::string exported = utcNow();
  reader.endSnapshot();
  for (const ColumnTable& t : tables.tables()) writeTable(w, t);
  const ColumnTable& trials = tables.at("trials");
  for (std::size_t i = 0; i < plan.trials.size(); ++i) {
    Handle group(H5Gopen2(w.file(), groupName(plan.trials[i].id).c_str(), H5P_DEFAULT), H5Gclose,
                 w.fail("opening group"));
    writeRowAttributes(w, group, trials, i);
  }
  w.textAttribute(w.file(), "format", "balancelab-export");
  w.scalarAttribute(w.file(), "format_version", H5T_NATIVE_INT64, std::int64_t{1});
  w.textAttribute(w.file(), "database", db_path);
  w.scalarAttribute(w.file(), "schema_version", H5T_NATIVE_INT64, std::int64_t{kSchemaVersion});
  w.textAttribute(w.file(), "exported_utc", exported);
  w.close();
  out.commit();
  report.files.push_back(o.path);
  report.sessions = static_cast<int>(plan.sessions.size());
  report.trials = static_cast<int>(plan.trials.size());
  report.events = n.events;
  report.frames = n.frames;
  if (o.progress) o.progress(done, plan.planned_samples);
  return report;
}

}  // namespace balance::data
