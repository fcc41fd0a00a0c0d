#include "data/hdf5_export.h"

#include <hdf5.h>

#include <algorithm>
#include <cstring>
#include <future>
#include <memory>
#include <optional>

#include "data/column_table.h"
#include "data/export_tables.h"
#include "data/file_export_info.h"
#include "data/sample_columns.h"
#include "data/shuffle_deflate.h"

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

// A trial's sample columns, written a chunk at a time into growing 1-D datasets. A column
// equal bit for bit to an earlier one of the same unit over the whole trial (the displayed
// state when there is no visual delay, the applied mv when no actuator stage changes it) is
// stored once: the later name is a hard link to the earlier dataset, which every reader
// follows as a dataset of its own (h5py, hdf5r, MATLAB's h5read). The column is not written
// while it stays equal; at its first difference it gets its own dataset, the equal part
// copied from the earlier one.
//
// A chunk's columns are compressed (shuffle + deflate, data/shuffle_deflate.h) by worker
// threads while the next chunk is read from the database, and written with H5Dwrite_chunk on
// this thread at the next flush (the file is the same for any number of threads;
// compress_threads = 0 runs HDF5's own filters inline instead, the benchmark's reference).
class TrialWriter {
 public:
  TrialWriter(Writer& w, hid_t group, std::vector<SampleColumn> columns, hsize_t chunk, int threads)
      : w_(w), group_(group), chunk_(chunk), threads_(static_cast<std::size_t>(threads)) {
    cols_.resize(columns.size());
    for (std::size_t i = 0; i < columns.size(); ++i) {
      cols_[i].column = std::move(columns[i]);
      cols_[i].values.reserve(chunk);
    }
  }

  void add(const StoredSample& s) {
    for (Column& c : cols_) {
      if (c.integer()) {
        c.steps.push_back(s.step);
      } else {
        c.values.push_back(sampleValue(s, c.column));
      }
    }
    if (++buffered_ == chunk_) flush();
  }

  // Writes what is buffered and links the columns that stayed equal to an earlier one.
  void finish() {
    flush();
    drain();
    for (Column& c : cols_) {
      if (c.set) continue;
      if (c.alias >= 0) {
        w_.check(
            H5Lcreate_hard(group_, cols_[static_cast<std::size_t>(c.alias)].column.name.c_str(),
                           group_, c.column.name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
            "linking " + c.column.name);
      } else {
        create(c);  // no samples at all
      }
    }
  }

 private:
  struct Column {
    SampleColumn column;
    std::optional<Handle> set;
    int alias = -1;  // the earlier column this one equals so far (not written)
    std::vector<double> values;
    std::vector<std::int64_t> steps;
    bool integer() const { return column.source == SampleColumn::Source::Step; }
    bool equals(const Column& o) const {
      return !integer() && !o.integer() && column.unit == o.column.unit &&
             std::memcmp(values.data(), o.values.data(), values.size() * sizeof(double)) == 0;
    }
  };

  void create(Column& c) {
    const hsize_t zero = 0, unlimited = H5S_UNLIMITED;
    Handle space(H5Screate_simple(1, &zero, &unlimited), H5Sclose, w_.fail(c.column.name));
    Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, w_.fail(c.column.name));
    w_.check(H5Pset_chunk(dcpl, 1, &chunk_), c.column.name);
    w_.check(H5Pset_shuffle(dcpl), c.column.name);
    w_.check(H5Pset_deflate(dcpl, static_cast<unsigned>(kSampleDeflate.level)), c.column.name);
    c.set.emplace(
        H5Dcreate2(group_, c.column.name.c_str(), c.integer() ? H5T_STD_I64LE : H5T_IEEE_F64LE,
                   space, H5P_DEFAULT, dcpl, H5P_DEFAULT),
        H5Dclose, w_.fail("creating " + c.column.name));
    w_.textAttribute(*c.set, "unit", c.column.unit);
  }

  // A chunk compressed by a worker, waiting to be written at row `first` of its column.
  struct Compressed {
    std::size_t column;
    hsize_t first, n;
    std::vector<unsigned char> bytes;
  };
  // The chunk of rows [first, first + n) as a dataset chunk stores it: padded with the fill
  // value 0 to the chunk size (an edge chunk is stored whole, the extent says where it ends).
  struct Pending {
    std::size_t column;
    hsize_t first, n;
    std::vector<double> values;
    std::vector<std::int64_t> steps;
  };

  // Writes the chunks the workers compressed (in column order, so the file does not depend on
  // their timing).
  void drain() {
    for (auto& job : jobs_) {
      for (Compressed& c : job.get()) {
        Column& col = cols_[c.column];
        const hsize_t size = c.first + c.n;
        w_.check(H5Dset_extent(*col.set, &size), "extending " + col.column.name);
        w_.check(H5Dwrite_chunk(*col.set, H5P_DEFAULT, 0, &c.first, c.bytes.size(), c.bytes.data()),
                 "writing " + col.column.name);
      }
    }
    jobs_.clear();
  }

  // Hands this chunk's columns to the workers (one share each).
  void compress(std::vector<Pending> chunks) {
    const std::size_t workers = threads_;
    const std::size_t per = (chunks.size() + workers - 1) / std::max<std::size_t>(1, workers);
    auto shared = std::make_shared<std::vector<Pending>>(std::move(chunks));
    for (std::size_t from = 0; from < shared->size(); from += per) {
      const std::size_t to = std::min(shared->size(), from + per);
      const hsize_t chunk = chunk_;
      jobs_.push_back(std::async(std::launch::async, [shared, from, to, chunk] {
        std::vector<Compressed> out;
        for (std::size_t i = from; i < to; ++i) {
          Pending& p = (*shared)[i];
          const bool integer = !p.steps.empty();
          if (integer)
            p.steps.resize(chunk, 0);
          else
            p.values.resize(chunk, 0.0);
          const void* data = integer ? static_cast<const void*>(p.steps.data()) : p.values.data();
          out.push_back({p.column, p.first, p.n, shuffleDeflate(data, 8, chunk, kSampleDeflate)});
        }
        return out;
      }));
    }
  }

  // Rows [first, first + n) of `c`'s dataset from `data` (through HDF5's own filters).
  void write(Column& c, hsize_t first, hsize_t n, const void* data) {
    const hsize_t size = first + n;
    w_.check(H5Dset_extent(*c.set, &size), "extending " + c.column.name);
    Handle file_space(H5Dget_space(*c.set), H5Sclose, w_.fail(c.column.name));
    w_.check(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, &first, nullptr, &n, nullptr),
             c.column.name);
    Handle mem(H5Screate_simple(1, &n, nullptr), H5Sclose, w_.fail(c.column.name));
    w_.check(H5Dwrite(*c.set, c.integer() ? H5T_NATIVE_INT64 : H5T_NATIVE_DOUBLE, mem, file_space,
                      H5P_DEFAULT, data),
             "writing " + c.column.name);
  }

  // A column that equalled `from` up to now gets its own dataset: the rows written so far
  // copied from `from`'s, a chunk at a time.
  void materialize(Column& c, Column& from) {
    drain();  // `from`'s chunks are all in the file
    create(c);
    std::vector<double> part(chunk_);
    for (hsize_t first = 0; first < written_; first += chunk_) {
      const hsize_t n = std::min(chunk_, written_ - first);
      Handle file_space(H5Dget_space(*from.set), H5Sclose, w_.fail(c.column.name));
      w_.check(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, &first, nullptr, &n, nullptr),
               c.column.name);
      Handle mem(H5Screate_simple(1, &n, nullptr), H5Sclose, w_.fail(c.column.name));
      w_.check(H5Dread(*from.set, H5T_NATIVE_DOUBLE, mem, file_space, H5P_DEFAULT, part.data()),
               "copying " + from.column.name);
      write(c, first, n, part.data());
    }
    c.alias = -1;
  }

  void flush() {
    if (buffered_ == 0) return;
    std::vector<Pending> chunks;
    for (std::size_t j = 0; j < cols_.size(); ++j) {
      Column& c = cols_[j];
      if (!c.set) {
        if (written_ == 0) {
          for (std::size_t i = 0; i < j && c.alias < 0; ++i) {
            if (cols_[i].set && c.equals(cols_[i])) c.alias = static_cast<int>(i);
          }
        }
        Column* from = c.alias >= 0 ? &cols_[static_cast<std::size_t>(c.alias)] : nullptr;
        if (from != nullptr && c.equals(*from)) continue;  // still equal: nothing to write
        if (from != nullptr) {
          materialize(c, *from);
        } else {
          create(c);
        }
      }
      if (threads_ == 0) {
        write(c, written_, buffered_,
              c.integer() ? static_cast<const void*>(c.steps.data()) : c.values.data());
        continue;
      }
      Pending p{j, written_, buffered_, {}, {}};
      if (c.integer()) {
        p.steps.swap(c.steps);
        c.steps.reserve(chunk_);
      } else {
        p.values = c.values;  // kept: a later column may still equal this one's chunk
      }
      chunks.push_back(std::move(p));
    }
    drain();  // the previous chunk's (its workers ran while this chunk was read)
    compress(std::move(chunks));
    for (Column& c : cols_) {
      c.values.clear();
      c.steps.clear();
    }
    written_ += buffered_;
    buffered_ = 0;
  }

  Writer& w_;
  hid_t group_;
  hsize_t chunk_;
  std::vector<Column> cols_;
  hsize_t buffered_ = 0, written_ = 0;
  std::size_t threads_;  // compressing workers, 0 = HDF5's filters inline
  std::vector<std::future<std::vector<Compressed>>> jobs_;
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
  FileExportPass pass(reader, o);
  const ExportPlan& plan = pass.plan();
  for (const TrialRecord& t : plan.trials) {
    Handle group(
        H5Gcreate2(w.file(), groupName(t.id).c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
        H5Gclose, w.fail("creating group " + groupName(t.id)));
    const hsize_t chunk =
        std::clamp<hsize_t>(static_cast<hsize_t>(t.n_samples.value_or(0)), 1024, kSampleChunk);
    TrialWriter samples(w, group, sampleColumnsOf(t), chunk, std::max(0, o.compress_threads));
    pass.readSamples(t, [&](const StoredSample& s) { samples.add(s); });
    samples.finish();
  }

  const std::string exported = pass.writeTables();
  for (const ColumnTable& t : pass.tables().tables()) writeTable(w, t);
  const ColumnTable& trials = pass.tables().at("trials");
  for (std::size_t i = 0; i < plan.trials.size(); ++i) {
    Handle group(H5Gopen2(w.file(), groupName(plan.trials[i].id).c_str(), H5P_DEFAULT), H5Gclose,
                 w.fail("opening group"));
    writeRowAttributes(w, group, trials, i);
  }
  const FileExportInfo info{.database = db_path, .exported_utc = exported};
  w.textAttribute(w.file(), "format", info.format);
  w.scalarAttribute(w.file(), "format_version", H5T_NATIVE_INT64, info.format_version);
  w.textAttribute(w.file(), "database", info.database);
  w.scalarAttribute(w.file(), "schema_version", H5T_NATIVE_INT64, info.schema_version);
  w.textAttribute(w.file(), "exported_utc", info.exported_utc);
  w.close();
  out.commit();
  return pass.report();
}

}  // namespace balance::data
