// Size and speed of the export formats (issue 14) on a database of one long trial: the file
// size of each format against the wide CSV, the export speed (samples/s, in-process, files on
// the real disk) and the time to load every sample into numpy/pandas (a Python subprocess:
// h5py for HDF5, scipy.io.loadmat for MAT, pandas.read_csv for CSV). A plain program (the
// table of docs/data.md "Size and speed"); run it in the Release build:
//
//   export_bench [--samples 1000000] [--dir /tmp/balancelab_export_bench] [--python python3]
//
// The database is made once by `balancelab simulate --duration N/1000 --db` (model 1.4.2 at
// 1 kHz) and kept in --dir for later runs.

#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "data/export.h"
#include "data/hdf5_export.h"
#include "data/mat_export.h"
#include "data/trial_reader.h"

namespace balance::data {
namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a) {
  return std::chrono::duration<double>(Clock::now() - a).count();
}

std::uintmax_t sizeOf(const std::string& path) {
  std::uintmax_t n = 0;
  if (std::filesystem::is_directory(path)) {
    for (const auto& e : std::filesystem::directory_iterator(path)) {
      if (e.path().filename() == "samples.csv" || e.path().filename() == "trials.csv") {
        n += e.file_size();
      }
    }
    return n;
  }
  return std::filesystem::file_size(path);
}

// The seconds a Python snippet reports for its load ("load_s=<t>" on stdout), or -1.
double pythonLoad(const std::string& python, const std::string& code) {
  const std::string cmd = python + " -c '" + code + "'";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) return -1;
  char buf[256] = {};
  double t = -1;
  while (std::fgets(buf, sizeof buf, p) != nullptr) {
    if (std::strncmp(buf, "load_s=", 7) == 0) t = std::atof(buf + 7);
  }
  ::pclose(p);
  return t;
}

int run(int argc, char** argv) {
  long samples = 1000000;
  std::string dir = "/tmp/balancelab_export_bench";
  // Debian's Python, where python3-h5py, -scipy and -pandas are (a pyenv's python3 earlier
  // on PATH has none of them).
  std::string python = "/usr/bin/python3";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--samples") samples = std::atol(argv[i + 1]);
    if (a == "--dir") dir = argv[i + 1];
    if (a == "--python") python = argv[i + 1];
  }
  std::filesystem::create_directories(dir);
  const std::string db = dir + "/bench_" + std::to_string(samples) + ".db";
  if (!std::filesystem::exists(db)) {
    const std::string cmd =
        std::string(BALANCELAB_BIN) +
        " simulate --model 1.4.2 --delay 0.08 --gains "
        "Px=-12.1845,Dx=-3.86346,Ppsi=16.3059,Dpsi=4.41983 --init x=0.1 --noise 0.05 "
        "--duration " +
        std::to_string(samples / 1000.0) + " --db " + db + " > /dev/null";
    if (std::system(cmd.c_str()) != 0) {
      std::fprintf(stderr, "export_bench: could not make %s\n", db.c_str());
      return 1;
    }
  }
  struct Row {
    std::string format, path, load;
    double export_s = 0, load_s = -1;
    std::uintmax_t bytes = 0;
  };
  std::vector<Row> rows = {
      {"csv (wide)", dir + "/wide",
       "import time,pandas as pd; t=time.time(); s=pd.read_csv(\"" + dir +
           "/wide/samples.csv\"); print(\"load_s=%f\" % (time.time()-t))"},
      {"csv (narrow) + trials.csv", dir + "/narrow",
       "import time,pandas as pd; t=time.time(); s=pd.read_csv(\"" + dir +
           "/narrow/samples.csv\"); tr=pd.read_csv(\"" + dir +
           "/narrow/trials.csv\"); print(\"load_s=%f\" % (time.time()-t))"},
      {"hdf5", dir + "/bench.h5",
       "import time,h5py,pandas as pd; t=time.time(); f=h5py.File(\"" + dir +
           "/bench.h5\"); fr=[pd.DataFrame({k: g[k][:] for k in g}) for n, g in f.items() if "
           "n.startswith(\"trial_\")]; print(\"load_s=%f\" % (time.time()-t))"},
      {"mat (v7)", dir + "/bench.mat",
       "import time,scipy.io; t=time.time(); m=scipy.io.loadmat(\"" + dir +
           "/bench.mat\"); print(\"load_s=%f\" % (time.time()-t))"},
  };
  // Reading alone, the part every format shares: the samples in step order from SQLite.
  double read_s = 0;
  {
    TrialReader reader(db);
    double sum = 0;
    const auto t0 = Clock::now();
    for (const TrialRecord& t : reader.trials()) {
      reader.forEachSample(t.id, [&](const StoredSample& s) { sum += s.state[0]; });
    }
    read_s = seconds(t0);
    if (sum == 42.0) std::printf(" ");  // keep the loop
  }
  for (Row& r : rows) {
    TrialReader reader(db);
    const auto t0 = Clock::now();
    if (r.format.rfind("csv", 0) == 0) {
      ExportOptions o;
      o.out_dir = r.path;
      o.layout = r.format == "csv (wide)" ? SampleLayout::Wide : SampleLayout::Narrow;
      exportDatabase(reader, db, o);
    } else if (r.format == "hdf5") {
      exportHdf5(reader, db, {r.path, {}, {}});
    } else {
      exportMat(reader, db, {r.path, {}, {}});
    }
    r.export_s = seconds(t0);
    r.bytes = sizeOf(r.path);
    r.load_s = pythonLoad(python, r.load);
  }
  std::printf(
      "| format | file size | vs wide CSV | export | load (Python) |\n|---|---|---|---|---|\n");
  for (const Row& r : rows) {
    std::printf("| %s | %.1f MB | 1/%.1f | %.2f s (%.2f M samples/s) | %.2f s |\n",
                r.format.c_str(), r.bytes / 1e6, double(rows[0].bytes) / double(r.bytes),
                r.export_s, samples / r.export_s / 1e6, r.load_s);
  }
  std::printf("\nreading the samples alone: %.2f s (%.2f M samples/s)\n", read_s,
              samples / read_s / 1e6);
  const std::string h5 = dir + "/bench.h5";
  std::printf("HDF5 into numpy alone (h5py, every column): %.2f s\n",
              pythonLoad(python, "import time,h5py; t=time.time(); f=h5py.File(\"" + h5 +
                                     "\"); c=[g[k][:] for n, g in f.items() if "
                                     "n.startswith(\"trial_\") for k in g]; "
                                     "print(\"load_s=%f\" % (time.time()-t))"));

  // The HDF5 export's compression on worker threads against HDF5's filters run inline (the
  // reference), alternating in this run so that the machine's load falls on both alike.
  constexpr int kReps = 5;
  std::vector<double> inline_s, threaded_s;
  for (int rep = 0; rep < kReps; ++rep) {
    for (const int threads : {0, 2}) {
      TrialReader reader(db);
      FileExportOptions o{h5, {}, {}};
      o.compress_threads = threads;
      const auto t0 = Clock::now();
      exportHdf5(reader, db, o);
      (threads == 0 ? inline_s : threaded_s).push_back(seconds(t0));
    }
  }
  std::sort(inline_s.begin(), inline_s.end());
  std::sort(threaded_s.begin(), threaded_s.end());
  const double a = inline_s[kReps / 2], b = threaded_s[kReps / 2];
  std::printf(
      "\nHDF5 export, median of %d alternating runs: HDF5's filters inline %.2f s (%.2f M "
      "samples/s), 2 compressing threads %.2f s (%.2f M samples/s): %.2fx\n",
      kReps, a, samples / a / 1e6, b, samples / b / 1e6, a / b);
  return 0;
}

}  // namespace
}  // namespace balance::data

int main(int argc, char** argv) {
  return balance::data::run(argc, argv);
}
