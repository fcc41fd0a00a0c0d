// The single-file exports and the CSV layouts loaded by the real readers an analyst uses:
// h5py and pandas, scipy.io.loadmat, GNU Octave, R (read.csv, merge(), hdf5r). Each reader's
// values are compared with the database read by Python's own sqlite3, bit for bit
// (tests/app/readers/). A reader that is not installed skips its test with the package to
// install (scripts/deps.sh installs them all, so CI runs every one).

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "tests/app/run_command.h"
#include "tests/app/stored_trials.h"
#include "tests/temp_files.h"

namespace balance {
namespace {
namespace BALANCE_UNITY_ID {

using testing::runBalancelab;

const std::string kReaders = std::string(BALANCE_SOURCE_DIR) + "/tests/app/readers/";

const testing::TempFiles temp{"balancelab_readers"};

// A shell command's output (stdout, then stderr) and exit code (tests/app/run_command.h).
testing::CommandResult shell(const std::string& cmd) {
  testing::CommandResult r = testing::runShell(cmd);
  r.out += r.err;
  return r;
}

// A reader's check, run through the shell: it exits 0 and its output says `says`.
void expectReaderSays(const std::string& cmd, const std::string& says) {
  const auto r = shell(cmd);
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find(says), std::string::npos) << r.out;
}

bool executable(const std::string& path) {
  return !path.empty() && ::access(path.c_str(), X_OK) == 0;
}

std::string python() {
  return BALANCE_PYTHON3;
}

// Python with `module`, or a skip message naming the Debian package.
std::string missingPython(const std::string& module, const std::string& package) {
  if (!executable(python())) return "python3 is not installed (Debian: python3)";
  if (shell(python() + " -c 'import " + module + "'").exit_code != 0) {
    return "the reader is missing: python3 cannot import " + module + " (Debian: " + package +
           "; scripts/deps.sh installs it)";
  }
  return "";
}

// Two sessions: the quickstart protocol (five trials, five conditions, events of every kind)
// and a stick-cart trial from simulate (another plant: phi instead of psi, other units).
class ExportReaders : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(temp("dir"));
    std::filesystem::create_directories(*dir_);
    db_ = new std::string(*dir_ + "/lab.db");
    const auto run = runBalancelab(testing::kQuickstartRun + *db_);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto sim = runBalancelab(
        "simulate --plant stick-cart --actuation force --gains P=1.5,D=0.15,Px=0.02,Dx=0.05 "
        "--delay 0.03 --visual-delay 0.0125 --noise 0.02 --init phi=0.01 --duration 2 "
        "--session 2 --db " +
        *db_);
    ASSERT_EQ(sim.exit_code, 0) << sim.err;
    for (const auto& [args, name] :
         std::vector<std::pair<std::string, std::string>>{{"--format hdf5 --out", "lab.h5"},
                                                          {"--format mat --out", "lab.mat"},
                                                          {"--out", "wide"},
                                                          {"--layout narrow --out", "narrow"}}) {
      const auto r = runBalancelab("export " + *db_ + " " + args + " " + *dir_ + "/" + name);
      ASSERT_EQ(r.exit_code, 0) << args << ": " << r.err;
    }
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*dir_);
    delete dir_;
    delete db_;
  }
  static std::string* dir_;
  static std::string* db_;
  const std::string& dir() const { return *dir_; }
  const std::string& db() const { return *db_; }
};
std::string* ExportReaders::dir_ = nullptr;
std::string* ExportReaders::db_ = nullptr;

TEST_F(ExportReaders, Hdf5LoadsInH5pyAndPandasBitIdenticalToTheDatabase) {
  if (const std::string m = missingPython("h5py", "python3-h5py"); !m.empty()) GTEST_SKIP() << m;
  expectReaderSays(python() + " " + kReaders + "hdf5_check.py " + db() + " " + dir() + "/lab.h5 " +
                       dir() + "/wide/trials.csv",
                   "ok: 6 trials");
}

TEST_F(ExportReaders, MatLoadsInScipyBitIdenticalToTheDatabase) {
  if (const std::string m = missingPython("scipy.io", "python3-scipy"); !m.empty()) {
    GTEST_SKIP() << m;
  }
  expectReaderSays(python() + " " + kReaders + "mat_check.py " + db() + " " + dir() + "/lab.mat",
                   "ok: 6 trials");
}

TEST_F(ExportReaders, MatLoadsInOctaveBitIdenticalToTheDatabase) {
  if (!executable(BALANCE_OCTAVE)) {
    GTEST_SKIP() << "the reader is missing: octave-cli not found (Debian: octave; scripts/deps.sh "
                    "installs it)";
  }
  if (const std::string m = missingPython("numpy", "python3-numpy"); !m.empty()) GTEST_SKIP() << m;
  const std::string out = dir() + "/octave";
  std::filesystem::create_directories(out);
  const auto r = shell(std::string(BALANCE_OCTAVE) + " --no-gui --no-init-file -q " + kReaders +
                       "octave_load.m " + dir() + "/lab.mat " + out);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("octave: 6 trials"), std::string::npos) << r.out;
  expectReaderSays(python() + " " + kReaders + "dump_check.py " + db() + " " + out + " octave",
                   "ok: 6 trials");
}

TEST_F(ExportReaders, RLoadsBothCsvLayoutsMergeGivesTheWideTableAndHdf5rReadsTheHdf5File) {
  if (!executable(BALANCE_RSCRIPT)) {
    GTEST_SKIP() << "the reader is missing: Rscript not found (Debian: r-base-core, "
                    "r-cran-hdf5r; scripts/deps.sh installs them)";
  }
  if (shell(std::string(BALANCE_RSCRIPT) + " -e 'library(hdf5r)'").exit_code != 0) {
    GTEST_SKIP() << "the reader is missing: R has no hdf5r (Debian: r-cran-hdf5r)";
  }
  const std::string out = dir() + "/r";
  std::filesystem::create_directories(out);
  const auto r = shell(std::string(BALANCE_RSCRIPT) + " " + kReaders + "r_load.R " + dir() +
                       "/wide " + dir() + "/narrow " + dir() + "/lab.h5 " + out);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("equal after merge()"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("R hdf5r: 6 trials"), std::string::npos) << r.out;
  const auto c = shell(python() + " " + kReaders + "dump_check.py " + db() + " " + out + " R");
  EXPECT_EQ(c.exit_code, 0) << c.out;
}

// The narrow layout carries trial_id, step, t and the signals; the trial columns are in
// trials.csv once per trial. Both hold the same samples.
TEST_F(ExportReaders, NarrowSamplesHoldOnlyTrialIdAndSignalsAndAreSmaller) {
  std::ifstream f(dir() + "/narrow/samples.csv");
  std::string header;
  std::getline(f, header);
  EXPECT_EQ(header,
            "trial_id,step,t,input,mv_cmd,mv,x,psi,phi,x_dot,psi_dot,phi_dot,perceived_x,"
            "perceived_psi,perceived_phi,perceived_x_dot,perceived_psi_dot,perceived_phi_dot");
  const auto narrow = std::filesystem::file_size(dir() + "/narrow/samples.csv");
  const auto wide = std::filesystem::file_size(dir() + "/wide/samples.csv");
  EXPECT_LT(narrow * 3, wide * 2) << narrow << " vs " << wide;
  EXPECT_EQ(shell("cmp " + dir() + "/narrow/trials.csv " + dir() + "/wide/trials.csv").exit_code,
            0);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance
