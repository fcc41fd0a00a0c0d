#pragma once
// Shared by the data/ tests: temporary database paths, a trial that balances, and a direct
// SQLite reading of what a store wrote (the test looks at the real file, not at the writer's
// own idea of it).

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <pwd.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "data/trial_store.h"
#include "protocols/trial_sink.h"
#include "sim/simulation.h"
#include "sim/trial_config.h"
#include "tests/temp_files.h"

namespace balance::testing {

// A fresh path under the test temp dir (the file and its -wal/-shm/.lock removed).
inline std::string tempDb(const std::string& name) {
  const std::string p =
      ::testing::TempDir() + "balancelab_" + name + "_" + std::to_string(::getpid()) + ".db";
  for (const char* suffix : {"", "-wal", "-shm", "-journal", ".lock"}) {
    std::remove((p + suffix).c_str());
  }
  return p;
}

// Runs f in a child process as an unprivileged user when the tests run as root (root writes
// read-only files anyway), and returns the text f returned. Without root, runs f here.
inline std::string runUnprivileged(const std::function<std::string()>& f) {
  if (::geteuid() != 0) return f();
  const passwd* nobody = ::getpwnam("nobody");
  if (nobody == nullptr) return "<no user 'nobody'>";
  int fds[2];
  if (::pipe(fds) != 0) return "<pipe failed>";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    std::string out = "<setuid failed>";
    if (::setgid(nobody->pw_gid) == 0 && ::setuid(nobody->pw_uid) == 0) out = f();
    [[maybe_unused]] const ssize_t n = ::write(fds[1], out.data(), out.size());
    ::close(fds[1]);
    ::_exit(0);
  }
  ::close(fds[1]);
  std::string out;
  char buf[512];
  ssize_t n = 0;
  while ((n = ::read(fds[0], buf, sizeof(buf))) > 0) out.append(buf, static_cast<std::size_t>(n));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return out;
}

// Paper 000 model 1.4.2 with gains that balance it at tau = 0.08 s (tests/sim/closed_loop_test).
inline sim::TrialConfig ballTorqueConfig(double duration = 2.0) {
  sim::TrialConfig c;
  c.plant = sim::PlantKind::BallBeam;
  c.actuation = sim::Actuation::Effort;
  c.reaction_delay = 0.08;
  c.visual_delay = 0.0405;
  c.gains = {{"Px", -12.1845}, {"Dx", -3.86346}, {"Ppsi", 16.3059}, {"Dpsi", 4.41983}};
  c.initial = {{"x", 0.1}};
  c.motor_noise = 0.05;
  c.seed = 7;
  c.duration = duration;
  return c;
}

inline protocols::SessionInfo sessionInfo(const std::string& subject = "S01", int number = 1) {
  protocols::SessionInfo s;
  s.study = "data-tests";
  s.study_version = "1";
  s.subject = subject;
  s.subject_fields = {{"handedness", "right"}};
  s.session_number = number;
  s.protocol_path = "tests/quick.toml";
  s.protocol_text = "[study]\nname = \"data-tests\"\n";
  s.app_version = "0.1.0";
  s.git_revision = "test";
  s.seed = 18446744073709551615ull;  // the largest seed: stored exactly as text
  s.host = "testhost";
  s.input_source = "model";
  s.mode = "headless";
  return s;
}

inline protocols::TrialInfo trialInfo(const sim::TrialConfig& c, int index = 1) {
  protocols::TrialInfo t;
  t.index = index;
  t.block = 1;
  t.block_name = "main";
  t.condition_name = "tau80";
  t.condition_json = "{\"reaction_delay\":0.08}";
  t.config = c;
  return t;
}

// Runs the trial's model subject for `steps` steps (or until it falls), feeding `sink`, and
// returns what was fed.
inline std::vector<sim::StepRecord> runModel(const sim::TrialConfig& c, protocols::TrialSink& sink,
                                             long steps) {
  const sim::ResolvedTrial r = sim::resolve(c);
  sim::Simulation s(r.plant, r.spec);
  std::vector<sim::StepRecord> fed;
  for (long k = 0; k < steps && s.failure() == nullptr; ++k) {
    fed.push_back(s.stepModel());
    sink.sample(fed.back());
  }
  return fed;
}

// A store with options `o` on `path` at the start of its first trial: a session begun
// (subject, number), the trial of config `c` begun, nothing logged yet.
inline std::unique_ptr<data::TrialStore> storeAtATrialStart(const std::string& path,
                                                            const data::StoreOptions& o,
                                                            const sim::TrialConfig& c,
                                                            const std::string& subject = "S01",
                                                            int number = 1) {
  auto store = data::openTrialStore(path, o);
  store->beginSession(sessionInfo(subject, number));
  store->beginTrial(trialInfo(c));
  return store;
}

// A store on `path` inside its first trial: a session begun, the trial of ballTorqueConfig()
// begun and `steps` model steps logged. The caller ends them, or does not (a killed writer).
inline std::unique_ptr<data::TrialStore> storeInATrial(const std::string& path, long steps,
                                                       const std::string& subject = "S01",
                                                       int number = 1) {
  auto store = storeAtATrialStart(path, {}, ballTorqueConfig(), subject, number);
  runModel(ballTorqueConfig(), *store, steps);
  return store;
}

// One session of one trial of `steps` steps, ended: timed out at steps ms, session completed.
inline void storeOneFinishedTrial(const std::string& path, long steps,
                                  const std::string& subject = "S01", int number = 1) {
  auto store = storeInATrial(path, steps, subject, number);
  store->endTrial({"timed_out", static_cast<double>(steps) / 1000.0, "", "", std::nullopt});
  store->endSession("completed");
}

// The message f() throws as E, or `none` when it returns.
template <class E, class F>
std::string errorText(F&& f, const std::string& none) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return none;
}

// A read-only look at the file with the SQLite C API.
class RawDb {
 public:
  explicit RawDb(const std::string& path) {
    if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
      ADD_FAILURE() << "cannot open " << path << ": " << sqlite3_errmsg(db_);
    }
  }
  ~RawDb() { sqlite3_close(db_); }
  RawDb(const RawDb&) = delete;
  RawDb& operator=(const RawDb&) = delete;

  // Every row of a query, each column as text (NULL as "NULL"); doubles are read separately.
  std::vector<std::vector<std::string>> rows(const std::string& sql) {
    std::vector<std::vector<std::string>> out;
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &st, nullptr) != SQLITE_OK) {
      ADD_FAILURE() << sql << ": " << sqlite3_errmsg(db_);
      return out;
    }
    while (sqlite3_step(st) == SQLITE_ROW) {
      std::vector<std::string> row;
      for (int i = 0; i < sqlite3_column_count(st); ++i) {
        const auto* t = reinterpret_cast<const char*>(sqlite3_column_text(st, i));
        row.push_back(t != nullptr ? t : "NULL");
      }
      out.push_back(row);
    }
    sqlite3_finalize(st);
    return out;
  }
  std::string text(const std::string& sql) {
    const auto r = rows(sql);
    return r.empty() || r[0].empty() ? std::string("<no row>") : r[0][0];
  }
  long long integer(const std::string& sql) { return std::stoll(text(sql)); }
  // One column of doubles, exactly as stored.
  std::vector<double> doubles(const std::string& sql) {
    std::vector<double> out;
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &st, nullptr) != SQLITE_OK) {
      ADD_FAILURE() << sql << ": " << sqlite3_errmsg(db_);
      return out;
    }
    while (sqlite3_step(st) == SQLITE_ROW) out.push_back(sqlite3_column_double(st, 0));
    sqlite3_finalize(st);
    return out;
  }

 private:
  sqlite3* db_ = nullptr;
};

}  // namespace balance::testing
