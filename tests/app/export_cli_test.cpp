// balancelab export / export check / export merge and simulate --db, run as a user runs them:
// the round trip simulate -> database -> export -> CSV, pandas loading it, and every way a
// database can be unusable (exit code 3, one line) or an argument wrong (exit code 2).

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "data/database.h"
#include "tests/app/run_command.h"
#include "tests/app/stored_trials.h"
#include "tests/data/csv_reader.h"
#include "tests/temp_files.h"

namespace balance {
namespace {
namespace BALANCE_UNITY_ID {

using testing::expectOneErrorLine;
using testing::kBall;
using testing::runBalancelab;
using testing::runShell;

const testing::TempFiles temp{"balancelab_cli"};

// A one-line message on stderr, nothing on stdout.
TEST(ExportCli, SimulateExportRereadGivesTheLoggedValues) {
  const std::string db = temp("roundtrip.db");
  const std::string series = temp("series.csv");
  const std::string dir = temp("roundtrip_out");
  const auto sim =
      runBalancelab(kBall + " --duration 3 --db " + db + " --out " + series + " --json");
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  const auto j = nlohmann::json::parse(sim.out);
  EXPECT_EQ(j["db"], db);
  EXPECT_EQ(j["trial_id"], 1);
  const auto ex = runBalancelab("export " + db + " --out " + dir + " --json");
  ASSERT_EQ(ex.exit_code, 0) << ex.err;
  EXPECT_EQ(nlohmann::json::parse(ex.out)["samples"], 3000);

  const auto want = testing::parseCsv(testing::readFile(series));
  const auto got = testing::parseCsv(testing::readFile(dir + "/samples.csv"));
  ASSERT_EQ(got.rows.size(), want.rows.size());
  for (const std::string& col : want.header) {
    for (std::size_t k = 0; k < want.rows.size(); ++k) {
      const double a = want.number(k, col);  // %.17g text
      const double b = got.number(k, col);   // shortest round-trip text
      ASSERT_EQ(std::memcmp(&a, &b, sizeof(double)), 0) << col << " row " << k;
    }
  }
  // And the trial's outcome in trials.csv matches what simulate printed.
  const auto trials = testing::parseCsv(testing::readFile(dir + "/trials.csv"));
  EXPECT_EQ(trials.at(0, "outcome"), "timed_out");
  EXPECT_EQ(trials.number(0, "survival_s"), j["survived_s"].get<double>());
  const auto meta = nlohmann::json::parse(testing::readFile(dir + "/sessions.json"));
  EXPECT_NE(
      meta["sessions"][0]["protocol"]["text"].get<std::string>().find("simulate --model 1.4.2"),
      std::string::npos);
  EXPECT_EQ(meta["sessions"][0]["git_revision"].get<std::string>().empty(), false);
}

TEST(ExportCli, PandasLoadsTheExportWithoutOptions) {
  const std::string db = temp("pandas.db");
  const std::string series = temp("pandas_series.csv");
  const std::string dir = temp("pandas_out");
  ASSERT_EQ(runBalancelab(kBall + " --duration 2 --db " + db + " --out " + series).exit_code, 0);
  ASSERT_EQ(runBalancelab("export " + db + " --out " + dir).exit_code, 0);
  ASSERT_EQ(runBalancelab("export " + db + " --out " + dir + " --format jsonl").exit_code, 0);
  const std::string cmd =
      std::string(BALANCE_PYTHON3) + " " + PANDAS_SCRIPT + " " + dir + " " + series + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string out;
  char buf[512];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof(buf), p)) > 0) out.append(buf, n);
  EXPECT_EQ(::pclose(p), 0) << out;
  EXPECT_EQ(out.substr(0, 3), "ok ") << out;
  std::cout << "pandas: " << out;
}

TEST(ExportCli, CheckReportsCountsAndExitsZero) {
  const std::string db = temp("check.db");
  ASSERT_EQ(runBalancelab(kBall + " --duration 1 --db " + db).exit_code, 0);
  const auto r = runBalancelab("export check " + db + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["ok"], true);
  EXPECT_EQ(j["integrity"][0], "ok");
  EXPECT_EQ(j["schema_version"], data::kSchemaVersion);
  EXPECT_EQ(j["counts"]["samples"], 1000);
  EXPECT_EQ(j["trials_by_status"]["ended"], 1);
}

TEST(ExportCli, MergeKeepsASessionOnceAndReportsClashingClaims) {
  const std::string a = temp("merge_a.db");
  const std::string b = temp("merge_b.db");
  const std::string out = temp("merge_all.db");
  ASSERT_EQ(runBalancelab(kBall + " --duration 0.5 --db " + a + " --subject S01").exit_code, 0);
  ASSERT_EQ(runBalancelab(kBall + " --duration 0.5 --db " + b + " --subject S01").exit_code, 0);
  const auto r =
      runBalancelab("export merge " + a + " " + b + " " + a + " --out " + out + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["sessions_added"], 2);
  EXPECT_EQ(j["duplicates_skipped"], 1);  // a, given twice
  ASSERT_EQ(j["conflicts"].size(), 1u);
  EXPECT_EQ(j["conflicts"][0]["kind"], "same_claim");  // two "S01 session 1"
  EXPECT_EQ(j["samples_added"], 1000);
}

TEST(ExportCli, AKilledSimulationIsRecoveredOnceWhenNextOpened) {
  const std::string db = temp("killed.db");
  // Long enough to be killed mid-trial (5.6 h of simulated time, 2e7 steps: inside the trial
  // budget of sim/trial_budget.h, which refuses 1e8), started directly so it can be killed
  // once its first samples are in the file (startup under sanitizers is slow).
  std::vector<std::string> words = {BALANCELAB_BIN};
  std::istringstream in(kBall + " --duration 20000 --db " + db);
  for (std::string w; in >> w;) words.push_back(w);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::vector<char*> argv;
    for (auto& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    ::freopen("/dev/null", "w", stdout);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  long logged = 0;
  int status = 0;
  for (int attempt = 0; attempt < 300 && logged == 0; ++attempt) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    // A simulation that ended on its own (refused, failed) is not waited for 300 times.
    ASSERT_EQ(::waitpid(pid, &status, WNOHANG), 0)
        << "the simulation ended before it was killed, exit status " << status;
    const auto c = runBalancelab("export check " + db + " --json");
    if (c.exit_code == 0) logged = nlohmann::json::parse(c.out)["counts"]["samples"].get<long>();
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  ASSERT_GT(logged, 0) << "the simulation never logged a sample";
  ASSERT_TRUE(WIFSIGNALED(status));
  const auto check = runBalancelab("export check " + db + " --json");
  ASSERT_EQ(check.exit_code, 0) << check.err;
  const auto j = nlohmann::json::parse(check.out);
  EXPECT_EQ(j["live_writer"], false);
  ASSERT_EQ(j["unfinished_trials"].size(), 1u);
  EXPECT_EQ(j["unfinished_trials"][0]["status"], "running");  // check changes nothing
  EXPECT_GT(j["unfinished_trials"][0]["samples"].get<long>(), 0);

  const std::string dir = temp("killed_out");
  const auto first = runBalancelab("export " + db + " --out " + dir);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_EQ(std::count(first.err.begin(), first.err.end(), '\n'), 1) << first.err;
  EXPECT_NE(first.err.find("trial 1 marked interrupted at t = "), std::string::npos) << first.err;
  const auto second = runBalancelab("export " + db + " --out " + dir);
  EXPECT_EQ(second.err, "");  // said once
  const auto trials = testing::parseCsv(testing::readFile(dir + "/trials.csv"));
  EXPECT_EQ(trials.at(0, "status"), "interrupted");
  EXPECT_EQ(trials.at(0, "n_samples"),
            std::to_string(j["unfinished_trials"][0]["samples"].get<long>()));
}

// ---- unusable databases: exit code 3 ----

TEST(ExportCli, NotABalancelabDatabase) {
  const std::string f = temp("notes.txt");
  std::ofstream(f) << "hello\n";
  expectOneErrorLine(runBalancelab(kBall + " --duration 0.1 --db " + f), 3,
                     "not a balancelab database");
  expectOneErrorLine(runBalancelab("export " + f + " --out " + temp("x")), 3,
                     "not a balancelab database");
  expectOneErrorLine(runBalancelab("export check " + f), 3, "not a balancelab database");
  expectOneErrorLine(runBalancelab("replay " + f + " --trial 1"), 3, "not a balancelab database");
  EXPECT_EQ(testing::readFile(f), "hello\n");
}

TEST(ExportCli, ANewerSchema) {
  const std::string db = temp("newer.db");
  ASSERT_EQ(runBalancelab(kBall + " --duration 0.1 --db " + db).exit_code, 0);
  ASSERT_EQ(std::system((std::string(BALANCE_PYTHON3) + " -c \"import sqlite3; sqlite3.connect('" +
                         db + "').execute('PRAGMA user_version = 4')\"")
                            .c_str()),
            0);
  expectOneErrorLine(runBalancelab("export " + db + " --out " + temp("y")), 3,
                     "written by a newer balancelab (schema version 4");
  expectOneErrorLine(runBalancelab(kBall + " --duration 0.1 --db " + db), 3, "upgrade balancelab");
}

TEST(ExportCli, AReadOnlyDatabase) {
  const std::string db = temp("readonly.db");
  ASSERT_EQ(runBalancelab(kBall + " --duration 0.1 --db " + db).exit_code, 0);
  ASSERT_EQ(::chmod(db.c_str(), 0444), 0);
  // Root writes read-only files anyway: run as nobody then.
  const std::string as =
      ::geteuid() == 0 ? "setpriv --reuid=65534 --regid=65534 --clear-groups " : "";
  const auto r = runShell(as + BALANCELAB_BIN + " " + kBall + " --duration 0.1 --db " + db);
  ::chmod(db.c_str(), 0644);
  expectOneErrorLine(r, 3, "read-only");
}

TEST(ExportCli, ADiskThatFillsUpMidSession) {
  // A real I/O error from the kernel: a file size limit (ulimit -f: 10 MB in 512-byte blocks)
  // with SIGXFSZ ignored, so write() fails with EFBIG as on a full disk. 600 s of samples
  // need ~90 MB.
  const std::string db = temp("full.db");
  const std::string cmd = "sh -c 'trap \"\" XFSZ; ulimit -f 20000; exec " +
                          std::string(BALANCELAB_BIN) + " " + kBall + " --duration 600 --db " + db +
                          "'";
  const auto r = runShell(cmd);
  expectOneErrorLine(r, 3, db + ": disk I/O error while");
  EXPECT_NE(r.err.find("everything committed before is kept"), std::string::npos);
  // Without the limit, the file opens, is intact, and holds what was committed.
  const auto check = runBalancelab("export check " + db + " --json");
  ASSERT_EQ(check.exit_code, 0) << check.err;
  const auto j = nlohmann::json::parse(check.out);
  EXPECT_EQ(j["integrity"][0], "ok");
  EXPECT_GT(j["counts"]["samples"].get<long>(), 0);
  EXPECT_LT(j["counts"]["samples"].get<long>(), 600000);
  EXPECT_EQ(j["trials_by_status"]["interrupted"], 1);
}

TEST(ExportCli, DamageIsReportedWithExitCode3) {
  const std::string db = temp("damaged.db");
  ASSERT_EQ(runBalancelab(kBall + " --duration 20 --db " + db).exit_code, 0);
  {
    std::fstream f(db, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(4096 * 30 + 64);
    const std::string junk(3000, '\x33');
    f.write(junk.data(), static_cast<std::streamsize>(junk.size()));
  }
  const auto r = runBalancelab("export check " + db);
  EXPECT_EQ(r.exit_code, 3) << r.out << r.err;
}

TEST(ExportCli, AMissingFile) {
  expectOneErrorLine(runBalancelab("export " + temp("nothing.db") + " --out " + temp("z")), 3,
                     "no such database file");
}

// ---- bad arguments: exit code 2 ----

struct BadArgs {
  std::string args;
  std::string message;
};

TEST(ExportCli, BadArgumentsExit2) {
  const std::string db = temp("args.db");
  ASSERT_EQ(runBalancelab(kBall + " --duration 0.1 --db " + db).exit_code, 0);
  const std::string out = " --out " + temp("args_out");
  for (const BadArgs& b : std::vector<BadArgs>{
           {"export " + db + out + " --format xml", "--format: 'xml' is not one of csv, jsonl"},
           {"export " + db + out + " --trials 5-3", "--trials: range '5-3' ends before it starts"},
           {"export " + db + out + " --trials 9", "--trials: no trial 9 in"},
           {"export " + db + out + " --trials 3,,4", "--trials: '3,,4' has an empty item"},
           {"export " + db + out + " --session 4", "--session: no session 4 in"},
           {"export " + db, "--out: give the directory"},
           {"export " + db + " --out " + db, "--out: "},
           {"export merge " + db + " --out " + db, "is the output database itself"},
           {"replay " + db + " --trial 9", "--trial: no trial 9 in the database"},
           {"replay " + db + " --trial 1 --drive input", "was played by the model subject"},
           {"replay " + db + " --trial 1 --drive fast", "--drive: 'fast' is not one of"},
       }) {
    SCOPED_TRACE(b.args);
    expectOneErrorLine(runBalancelab(b.args), 2, b.message);
  }
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance
