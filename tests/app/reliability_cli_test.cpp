// balancelab as a hostile lab uses it (issue 17): a file-size limit, runaway trial costs under a
// memory cap, a damaged file, read-only places, shutdown signals, and the small ways of
// getting input wrong. Every answer is one line and an exit code: never a crash, a hang, an
// uncaught exception or a silent fallback.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sqlite3.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "tests/app/run_command.h"
#include "tests/app/stored_trials.h"
#include "tests/temp_files.h"

namespace balance {
namespace {
namespace BALANCE_UNITY_ID {

using testing::CommandResult;
using testing::expectOneErrorLine;
using testing::kBall;
using testing::runBalancelab;
using testing::runShell;

const std::string kBin = BALANCELAB_BIN;
const std::string kLibrary = std::string(BALANCE_SOURCE_DIR) + "/protocols/library/";
const std::string kQuick = kLibrary + "quickstart.toml";
const testing::TempFiles temp{"balancelab_rel"};

// One line on stderr with `fragment`, and the exit code.
nlohmann::json check(const std::string& db) {
  const auto r = runBalancelab("export check " + db + " --json");
  return r.out.empty() ? nlohmann::json() : nlohmann::json::parse(r.out);
}

// As the unprivileged user when the tests run as root (root writes read-only files anyway).
std::string asUser() {
  return ::geteuid() == 0 ? "setpriv --reuid=65534 --regid=65534 --clear-groups " : "";
}

// ---- 2: a real file-size limit (ulimit -f) reaches the error path ----

TEST(ReliabilityCli, AFileSizeLimitIsADiskErrorNotADeath) {
  // No `trap "" XFSZ` here: balancelab ignores SIGXFSZ itself, so EFBIG reaches the error
  // path: one line, exit 3, the session marked failed. (10 MB limit; 600 s need ~90 MB.)
  const std::string db = temp("fsize.db");
  auto r = runShell("sh -c 'ulimit -f 20000; exec " + kBin + " " + kBall + " --duration 600 --db " +
                    db + "'");
  expectOneErrorLine(r, 3, db + ": disk I/O error while");
  auto j = check(db);
  EXPECT_EQ(j["trials_by_status"]["running"], nullptr) << j.dump();
  EXPECT_EQ(j["sessions_by_status"]["failed"], 1) << j.dump();

  const std::string rdb = temp("fsize_run.db");
  r = runShell("sh -c 'ulimit -f 2000; exec " + kBin + " run " + kLibrary +
               "stick-length.toml --subject S01 --seed 1 --quiet --db " + rdb + "'");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find(rdb + ": disk I/O error"), std::string::npos) << r.err;
  j = check(rdb);
  EXPECT_EQ(j["sessions_by_status"]["failed"], 1) << j.dump();

  // Export to a "full disk": exit 3, and no partial file under the final name.
  const std::string big = temp("fsize_big.db");
  ASSERT_EQ(runBalancelab(kBall + " --duration 60 --db " + big).exit_code, 0);
  const std::string out = temp("fsize_out");
  r = runShell("sh -c 'ulimit -f 4096; exec " + kBin + " export " + big + " --out " + out + "'");
  expectOneErrorLine(r, 3, "samples.csv' failed");
  for (const auto& e : std::filesystem::directory_iterator(out)) {
    ADD_FAILURE() << "left in the export folder: " << e.path();
  }
}

// ---- 3: a trial's cost is bounded before it starts, under a memory cap ----

struct Extreme {
  std::string args;
  std::string names;  // the option (or protocol key) the one line must name
};

// Runs balancelab with a memory cap and a time limit: a crash, a hang or an out-of-memory
// death fails the test; the answer must be one line naming the option, exit 2.
CommandResult runCapped(const std::string& args) {
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer reserves terabytes of address space, so no RLIMIT_AS: cap what it may
  // allocate instead (a larger request then fails as it would under a real cap).
  const std::string cap =
      "env ASAN_OPTIONS=detect_leaks=0:allocator_may_return_null=1:max_allocation_size_mb=1024:"
      "hard_rss_limit_mb=2048 ";
#else
  const std::string cap = "prlimit --as=2147483648 ";  // 2 GB of address space
#endif
  return runShell("timeout -s KILL 60 " + cap + kBin + " " + args);
}

std::string protocolWith(const std::string& name, const std::string& defaults) {
  const std::string p = temp(name + ".toml");
  std::ofstream(p) << "[study]\nname = \"t\"\nversion = \"1\"\n[defaults]\nplant = "
                      "\"ball-beam\"\nactuation = \"angle\"\nduration = 2.0\ninitial = { x = 0.1 "
                      "}\n"
                   << defaults
                   << "\n[defaults.model]\ngains = { Px = 0.0896164, Dx = 0.156697 }\n"
                      "reaction_delay = 0.1\n[[blocks]]\nname = \"b\"\n";
  return p;
}

TEST(ReliabilityCli, ExtremeValuesAreRefusedBeforeTheyCostAnything) {
  const std::string db = temp("extreme.db");
  const std::string tiny_dt = protocolWith("tiny_dt", "dt = 1e-9");
  const std::string small_dt = protocolWith("small_dt", "dt = 1e-8");
  const std::string long_trial = protocolWith("long_trial", "duration = 1e12");
  const std::string long_delay = protocolWith("long_delay", "visual_delay = 1e6");
  const std::string stick = "--plant stick-cart --actuation force --gains P=40,D=10";
  for (const Extreme& x : std::vector<Extreme>{
           {"check " + tiny_dt, "dt = 1e-09 s makes 2e+09 physics steps"},
           {"check " + small_dt, "dt = 1e-08 s makes"},
           {"check " + long_trial, "duration"},  // the key's own range, [0, 3600] s
           {"check " + long_delay, "visual_delay"},
           {"run " + tiny_dt + " --subject S01 --db " + db, "dt = 1e-09 s makes"},
           {"run " + long_delay + " --subject S01 --db " + db, "visual_delay"},
           {kBall + " --dt 1e-9", "--dt: 1e-09 s makes"},
           {kBall + " --dt 1e-12", "--dt: 1e-12 s makes"},
           {kBall + " --dt 1e-7 --duration 1", "--dt: 1e-07 s makes a delay history"},
           {kBall + " --duration 1e12", "--duration: 1e+12 s makes"},
           {kBall + " --duration 1e12 --db " + db, "--duration: 1e+12 s makes"},
           {kBall + " --duration 1e-300", "shorter than one physics step"},
           {kBall + " --duration 1e-300 --db " + db, "shorter than one physics step"},
           {"simulate --model 1.4.2 --delay 1e6 --gains Px=-12,Dx=-4,Ppsi=16,Dpsi=4", "--delay:"},
           {"simulate --model 1.4.2 --delay 1e300 --gains Px=-12,Dx=-4,Ppsi=16,Dpsi=4",
            "--delay: 1e+300 s is longer than the longest delay"},
           {kBall + " --visual-delay 1e9", "--visual-delay: 1e+09 s"},
           {kBall + " --motor-delay 1e9", "--motor-delay: 1e+09 s"},
           {"analyze roots " + stick + " --delay 1e6", "--delay: 1e+06 s"},
           {"analyze roots " + stick + " --delay 0.1 --visual-delay 1e300", "--visual-delay"},
           {"analyze chart " + stick + " --delay 1e6 --x P:0:100:10 --y D:0:50:10", "--delay"},
           {"analyze dcurves " + stick + " --delay 1e6 --x P:0:100:10 --y D:0:50:10", "--delay"},
           {"analyze critical-delay --plant stick-cart --actuation force --tau-max 1e300",
            "--tau-max"},
           {"analyze sweep --plant reaction-wheel --actuation torque --delay 0.01 --sampling 0.01 "
            "--duration 1e12 --x pphi:0:10:5 --y dphi:0:10:5",
            "--duration"},
       }) {
    SCOPED_TRACE(x.args);
    const CommandResult r = runCapped(x.args);
    expectOneErrorLine(r, 2, x.names);
  }
  EXPECT_FALSE(std::filesystem::exists(db));  // nothing was written before the refusal
}

// ---- 5: writers refuse a damaged database ----

TEST(ReliabilityCli, WritersRefuseADamagedDatabase) {
  const std::string db = temp("damaged.db");
  ASSERT_EQ(runBalancelab(kBall + " --duration 30 --db " + db).exit_code, 0);
  {
    std::mt19937 rng(8);
    std::string junk(8192, '\0');
    for (char& c : junk) c = static_cast<char>(rng());
    const auto size = std::filesystem::file_size(db);
    std::fstream f(db, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(size / 2));
    f.write(junk.data(), static_cast<std::streamsize>(junk.size()));
  }
  const auto before = std::filesystem::file_size(db);
  EXPECT_EQ(runBalancelab("export check " + db).exit_code, 3);
  for (const std::string& writer :
       {kBall + " --duration 1 --db " + db, "run " + kQuick + " --subject S01 --db " + db}) {
    SCOPED_TRACE(writer);
    const auto r = runBalancelab(writer);
    EXPECT_EQ(r.exit_code, 3) << r.err;
    EXPECT_TRUE(r.err.find(db + ": the database is damaged") != std::string::npos ||
                r.err.find(db + ": the database is corrupt") != std::string::npos)
        << r.err;
  }
  EXPECT_EQ(std::filesystem::file_size(db), before);
}

// ---- 4: an empty file is refused by every command alike ----

TEST(ReliabilityCli, AnEmptyFileIsRefusedByEveryCommand) {
  const std::string db = temp("empty.db");
  std::ofstream(db).close();
  for (const std::string& cmd :
       {kBall + " --duration 0.1 --db " + db, "run " + kQuick + " --subject S01 --db " + db,
        "export " + db + " --out " + temp("empty_out"), "export check " + db,
        "replay " + db + " --trial 1"}) {
    SCOPED_TRACE(cmd);
    expectOneErrorLine(runBalancelab(cmd), 3, db + ": an empty file (0 bytes)");
  }
}

// ---- 6: read-only places ----

TEST(ReliabilityCli, ReadingCommandsWorkInAReadOnlyFolder) {
  const std::string dir = temp("rofolder");
  std::filesystem::create_directories(dir);
  const std::string db = dir + "/lab.db";
  ASSERT_EQ(runBalancelab(kBall + " --duration 1 --db " + db).exit_code, 0);
  ASSERT_EQ(::chmod(dir.c_str(), 0555), 0);
  const std::string out = temp("rofolder_out");
  std::filesystem::create_directories(out);
  ::chmod(out.c_str(), 0777);
  const auto ex = runShell(asUser() + kBin + " export " + db + " --out " + out);
  const auto ck = runShell(asUser() + kBin + " export check " + db);
  const auto rp = runShell(asUser() + kBin + " replay " + db + " --trial 1");
  ::chmod(dir.c_str(), 0755);
  EXPECT_EQ(ex.exit_code, 0) << ex.err;
  EXPECT_EQ(ck.exit_code, 0) << ck.err;
  EXPECT_EQ(rp.exit_code, 0) << rp.err;
  EXPECT_TRUE(std::filesystem::exists(out + "/samples.csv"));
}

TEST(ReliabilityCli, AReadOnlyFileLeftByACrashSaysItCouldNotBeRecovered) {
  const std::string db = temp("ro_crash.db");
  // A session killed mid-trial, then the file made read-only (copied off an archive). An
  // hour of sim time: a Release build runs 600 s in 1.5 s, which let the trial end before
  // the kill (the no-UI build's run of this test).
  runShell("timeout -s KILL 1.5 " + kBin + " " + kBall + " --duration 3600 --db " + db);
  ASSERT_TRUE(std::filesystem::exists(db));
  ASSERT_EQ(::chmod(db.c_str(), 0444), 0);
  const std::string out = temp("ro_crash_out");
  std::filesystem::create_directories(out);
  ::chmod(out.c_str(), 0777);
  const auto r = runShell(asUser() + kBin + " export " + db + " --out " + out);
  ::chmod(db.c_str(), 0644);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find(db + ": recovery was not possible (the file is read-only): 1 session and "
                            "1 trial left unfinished"),
            std::string::npos)
      << r.err;
  // Said once (a second line may say that a -wal file beside it cannot be applied here).
  EXPECT_EQ(r.err.find("recovery was not possible"), r.err.rfind("recovery was not possible"));
}

// ---- 7: one subject-code rule ----

TEST(ReliabilityCli, SimulateStoresOnlyASubjectCode) {
  const std::string db = temp("subject.db");
  expectOneErrorLine(runBalancelab(kBall + " --duration 0.1 --db " + db + " --subject 'Jane Doe'"),
                     2, "--subject: 'Jane Doe' is not a subject code");
  const std::string huge(100000, 'A');
  const auto r = runBalancelab(kBall + " --duration 0.1 --db " + db + " --subject " + huge);
  expectOneErrorLine(r, 2, "(100000 characters) is not a subject code");
  EXPECT_LT(r.err.size(), 400u);  // the value is cut, not quoted whole
  EXPECT_FALSE(std::filesystem::exists(db));
  EXPECT_EQ(runBalancelab(kBall + " --duration 0.1 --db " + db + " --subject S-07").exit_code, 0);
}

// ---- 8: SIGTERM and SIGHUP end a session as SIGINT does ----

// `command` (through sh, which execs it: same pid, default signal dispositions) with stdout
// to /dev/null, sent `sig` once `db` holds a row of `table` plus 0.3 s: the session has begun.
// (A fixed delay failed under the sanitizers on a loaded machine, where the process had not
// opened its database after 2 s.) Returns its exit code, 128 + n for a death by signal n.
int signalOnceStored(const std::string& command, const std::string& db, const std::string& table,
                     int sig) {
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t defaults;
  sigemptyset(&defaults);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&defaults, s);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 1, "/dev/null", O_WRONLY, 0);
  const std::string line = "exec " + command;
  char* argv[] = {const_cast<char*>("sh"), const_cast<char*>("-c"), const_cast<char*>(line.c_str()),
                  nullptr};
  pid_t pid = 0;
  EXPECT_EQ(posix_spawn(&pid, "/bin/sh", &files, &attr, argv, environ), 0);
  posix_spawn_file_actions_destroy(&files);
  posix_spawnattr_destroy(&attr);
  const auto stored = [&] {
    if (!std::filesystem::exists(db)) return false;
    sqlite3* h = nullptr;
    bool yes = false;
    if (sqlite3_open_v2(db.c_str(), &h, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
      sqlite3_stmt* q = nullptr;
      if (sqlite3_prepare_v2(h, ("SELECT count(*) FROM " + table).c_str(), -1, &q, nullptr) ==
              SQLITE_OK &&
          sqlite3_step(q) == SQLITE_ROW) {
        yes = sqlite3_column_int(q, 0) > 0;
      }
      sqlite3_finalize(q);
    }
    sqlite3_close(h);
    return yes;
  };
  for (int i = 0; i < 1200 && !stored(); ++i) usleep(100'000);
  EXPECT_TRUE(stored()) << command << ": no row in " << table << " after 120 s";
  usleep(300'000);
  kill(pid, sig);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

TEST(ReliabilityCli, ShutdownSignalsAbortTheSessionAndMarkIt) {
  struct Case {
    std::string signal;
    int sig;
    int code;
  };
  for (const Case& c :
       {Case{"TERM", SIGTERM, 143}, Case{"HUP", SIGHUP, 129}, Case{"INT", SIGINT, 130}}) {
    SCOPED_TRACE(c.signal);
    const std::string db = temp("signal_" + c.signal + ".db");
    EXPECT_EQ(signalOnceStored(
                  kBin + " run " + kQuick + " --subject S01 --seed 1 --realtime --quiet --db " + db,
                  db, "sessions", c.sig),
              c.code);
    auto j = check(db);
    EXPECT_EQ(j["sessions_by_status"]["aborted"], 1) << j.dump();
    EXPECT_EQ(j["trials_by_status"]["running"], nullptr) << j.dump();
    // simulate --db as fast as possible, stopped mid-trial.
    const std::string sdb = temp("signal_sim_" + c.signal + ".db");
    EXPECT_EQ(
        signalOnceStored(kBin + " " + kBall + " --duration 5000 --db " + sdb, sdb, "trials", c.sig),
        c.code);
    j = check(sdb);
    EXPECT_EQ(j["sessions_by_status"]["aborted"], 1) << j.dump();
    EXPECT_EQ(j["trials_by_status"]["ended"], 1) << j.dump();
  }
}

// ---- 10: the small ones ----

TEST(ReliabilityCli, SmallMistakesGetOneClearLine) {
  const std::string db = temp("small.db");
  const std::string ball = kLibrary + "seesaw-ball.toml";
  expectOneErrorLine(runBalancelab("run " + ball + " --subject S01 --db " + db +
                                   " --field age=30 --field age=31 --field handedness=left"),
                     2, "--field: 'age' is given twice ('30' and '31')");
  const std::string dir = temp("a_folder");
  std::filesystem::create_directories(dir);
  expectOneErrorLine(runBalancelab("check " + dir), 2, dir + ": is a folder, not a file");
  expectOneErrorLine(runBalancelab("run " + dir + " --subject S01 --db " + db), 2,
                     dir + ": is a folder, not a file");
  expectOneErrorLine(
      runBalancelab("run " + kQuick + " --subject S01 --db " + db + " --input script:" + dir), 2,
      "is a folder, not a file: give the path of the input script");
  expectOneErrorLine(runBalancelab("run /nonexistent/p.toml --subject S01 --db " + db), 2,
                     "/nonexistent/p.toml: cannot read the file");
  expectOneErrorLine(runBalancelab("run " + kQuick + " --subject S01 --db " + db +
                                   " --input script:/nonexistent.csv"),
                     2, "/nonexistent.csv: cannot read the file");
  const auto zero = runShell("timeout -s KILL 20 " + kBin + " run " + kQuick +
                             " --subject S01 --db " + db + " --input script:/dev/zero");
  expectOneErrorLine(zero, 2, "not a regular file");
  const std::string fifo = temp("fifo.csv");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto blocked = runShell("timeout -s KILL 20 " + kBin + " run " + kQuick +
                                " --subject S01 --db " + db + " --input script:" + fifo);
  expectOneErrorLine(blocked, 2, "not a regular file");
  std::remove(fifo.c_str());
  EXPECT_FALSE(std::filesystem::exists(db));
  // A script as a spreadsheet saves it (a byte-order mark) runs.
  const std::string bom = temp("bom.csv");
  std::ofstream(bom) << "\xEF\xBB\xBFt,u\n0,0.1\n";
  auto r = runBalancelab("run " + kQuick + " --subject S01 --seed 1 --quiet --db " + db +
                         " --input script:" + bom);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // A NUL byte after a number is not a number.
  const std::string nul = temp("nul.csv");
  std::ofstream(nul) << std::string("t,u\n0,0.1") + '\0' + "\n";
  r = runBalancelab("run " + kQuick + " --subject S01 --db " + db + " --input script:" + nul);
  expectOneErrorLine(r, 2, "u = '0.1");
  // A misspelt subcommand is named.
  expectOneErrorLine(runBalancelab("analyze frobnicate"), 2, "frobnicate");
  // A huge value is cut in the message.
  const std::string mega(100000, '7');
  r = runBalancelab(kBall + " --duration " + mega + "x");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_LT(r.err.size(), 2500u);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance
