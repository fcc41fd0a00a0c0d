// export --format hdf5 / mat and --layout, as a user meets them: what is written, and every
// bad input (an unknown format or layout, an output that cannot be written, a trial that does
// not exist, a disk that fills up) as one line with exit code 2 or 3 and no file left behind.
// The values themselves are checked by the real readers (export_readers_test.cpp).

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/app/run_command.h"
#include "tests/app/stored_trials.h"
#include "tests/temp_files.h"

namespace balance {
namespace {
namespace BALANCE_UNITY_ID {

using testing::kBall;
using testing::runBalancelab;
using testing::runShell;

const testing::TempFiles temp{"balancelab_formats"};

// ... and nothing on stdout.
void expectOneLine(const testing::CommandResult& r, int code, const std::string& fragment) {
  testing::expectOneErrorLine(r, code, fragment);
  EXPECT_TRUE(r.out.empty()) << r.out;
}

// Nothing named like `path` (the file or its .partial-XXXXXX) in its folder.
void expectNoFile(const std::string& path) {
  const std::filesystem::path p(path);
  for (const auto& e : std::filesystem::directory_iterator(p.parent_path())) {
    EXPECT_EQ(e.path().filename().string().rfind(p.filename().string(), 0), std::string::npos)
        << e.path();
  }
}

class ExportFormatsCli : public testing::SuiteDatabase<ExportFormatsCli> {
 protected:
  static void SetUpTestSuite() {
    db_ = new std::string(temp("lab.db"));
    ASSERT_EQ(runBalancelab(kBall + " --duration 2 --db " + *db_).exit_code, 0);
  }
};

TEST_F(ExportFormatsCli, Hdf5AndMatWriteOneFileEachAndReportIt) {
  for (const char* f : {"hdf5", "mat"}) {
    const std::string out = temp(std::string("one.") + f);
    const auto r = runBalancelab("export " + db() + " --format " + f + " --out " + out + " --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["samples"], 2000);
    EXPECT_EQ(j["trials"], 1);
    ASSERT_EQ(j["files"].size(), 1u);
    EXPECT_EQ(j["files"][0], out);
    EXPECT_GT(std::filesystem::file_size(out), 10000u);
    // signature: HDF5's at offset 0, MAT 5's text header
    const std::string head = testing::readFile(out).substr(0, 8);
    EXPECT_EQ(head, std::string(f) == "hdf5" ? std::string("\x89HDF\r\n\x1a\n") : "MATLAB 5") << f;
    std::filesystem::remove(out);
  }
}

TEST_F(ExportFormatsCli, UnknownFormatOrLayoutIsExit2) {
  expectOneLine(runBalancelab("export " + db() + " --format xlsx --out " + temp("x")), 2,
                "--format: 'xlsx' is not one of csv, jsonl, hdf5, mat");
  expectOneLine(runBalancelab("export " + db() + " --layout tall --out " + temp("x")), 2,
                "--layout: 'tall' is not one of wide, narrow");
  expectOneLine(
      runBalancelab("export " + db() + " --format hdf5 --layout narrow --out " + temp("x.h5")), 2,
      "--layout: applies to csv and jsonl");
}

TEST_F(ExportFormatsCli, AFolderForAOneFileFormatIsExit2) {
  const std::string dir = temp("folder");
  std::filesystem::create_directories(dir);
  expectOneLine(
      runBalancelab("export " + db() + " --format hdf5 --out " + dir), 2,
      "is a directory; --format hdf5 writes one file: give its name, e.g. " + dir + "/lab.h5");
  expectOneLine(runBalancelab("export " + db() + " --format mat"), 2, "--out: give the file");
}

TEST_F(ExportFormatsCli, AnUnwritableOutputIsExit3AndLeavesNothing) {
  for (const char* f : {"hdf5", "mat"}) {
    const std::string out = temp("missing_folder") + "/lab.out";
    expectOneLine(runBalancelab("export " + db() + " --format " + f + " --out " + out), 3,
                  "cannot write '" + out + "': No such file or directory");
  }
  // A folder the user cannot write (root writes anyway: run as nobody then).
  const std::string dir = temp("readonly_folder");
  std::filesystem::create_directories(dir);
  std::filesystem::permissions(dir, std::filesystem::perms(0555));
  const std::string as =
      ::geteuid() == 0 ? "setpriv --reuid=65534 --regid=65534 --clear-groups " : "";
  const auto r =
      runShell(as + BALANCELAB_BIN + " export " + db() + " --format hdf5 --out " + dir + "/lab.h5");
  std::filesystem::permissions(dir, std::filesystem::perms(0755));
  expectOneLine(r, 3, "Permission denied");
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

TEST_F(ExportFormatsCli, ATrialThatDoesNotExistIsExit2) {
  expectOneLine(
      runBalancelab("export " + db() + " --format hdf5 --trials 99 --out " + temp("t.h5")), 2,
      "--trials: no trial 99 in " + db());
}

TEST(ExportFormatsFull, ADiskThatFillsUpLeavesNoFile) {
  // A file size limit (ulimit -f, 512-byte blocks) with SIGXFSZ ignored: write() fails with
  // EFBIG as on a full disk. 60 s of samples are ~5 MB of HDF5 or MAT; the limit is 1 MB.
  const std::string db = temp("big.db");
  ASSERT_EQ(runBalancelab(kBall + " --duration 60 --db " + db).exit_code, 0);
  for (const char* f : {"hdf5", "mat"}) {
    const std::string out = temp(std::string("full.") + f);
    const auto r =
        runShell("sh -c 'trap \"\" XFSZ; ulimit -f 2000; exec " + std::string(BALANCELAB_BIN) +
                 " export " + db + " --format " + f + " --out " + out + "'");
    expectOneLine(r, 3, "writing '" + out + "' failed");
    expectNoFile(out);
  }
  std::filesystem::remove(db);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance
