// The SQLite TrialSink: what a session writes is in the file, exactly; rows exist from the
// start; order errors and bad files are refused with a clear message.

#include "data/trial_store.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <thread>

#include "data/digest.h"
#include "data/trial_reader.h"
#include "sim/spec_error.h"
#include "tests/data/store_fixtures.h"

namespace balance::data {
namespace {
namespace BALANCE_UNITY_ID {

using testing::RawDb;

TEST(TrialStore, WritesASessionExactly) {
  const std::string path = testing::tempDb("exact");
  const sim::TrialConfig c = testing::ballTorqueConfig(2.0);
  std::vector<sim::StepRecord> fed;
  std::int64_t session = 0;
  std::int64_t trial = 0;
  {
    auto store = openTrialStore(path);
    session = store->beginSession(testing::sessionInfo());
    store->event({0.0, "countdown", "{\"seconds\":3}"});
    trial = store->beginTrial(testing::trialInfo(c));
    store->event({0.0, "start", "{}"});
    fed = testing::runModel(c, *store, 2000);
    store->frame({0, 0.016, 0.0, 0.016, false});
    store->frame({1, 0.050, 0.033, 0.034, true});
    store->endTrial({"timed_out", 2.0, "", "", std::nullopt});
    store->endSession("completed");
    EXPECT_EQ(store->stats().samples_committed, 2000);
    EXPECT_EQ(store->stats().samples_dropped, 0);
  }
  ASSERT_EQ(fed.size(), 2000u);

  RawDb db(path);
  EXPECT_EQ(db.text("PRAGMA integrity_check"), "ok");
  EXPECT_EQ(db.integer("PRAGMA user_version"), kSchemaVersion);
  EXPECT_EQ(db.integer("PRAGMA application_id"), 0x424C6162);
  const auto s = db.rows(
      "SELECT status, seed, protocol_sha256, subject_fields_json, app_version, "
      "ended_utc IS NOT NULL, length(uuid) FROM sessions WHERE session_id = " +
      std::to_string(session))[0];
  EXPECT_EQ(s[0], "completed");
  EXPECT_EQ(s[1], "18446744073709551615");
  EXPECT_EQ(s[2], sha256Hex(testing::sessionInfo().protocol_text));
  EXPECT_EQ(s[3], "{\"handedness\":\"right\"}");
  EXPECT_EQ(s[4], "0.1.0");
  EXPECT_EQ(s[5], "1");
  EXPECT_EQ(s[6], "36");
  EXPECT_EQ(db.text("SELECT code FROM subjects"), "S01");

  const auto t = db.rows(
      "SELECT status, outcome, plant, actuation, mv_unit, reaction_delay, "
      "kernel, seed, Px, Ppsi, Pphi, saturation, n_samples, end_t, "
      "condition_name FROM trials WHERE trial_id = " +
      std::to_string(trial))[0];
  EXPECT_EQ(t[0], "ended");
  EXPECT_EQ(t[1], "timed_out");
  EXPECT_EQ(t[2], "ball-beam");
  EXPECT_EQ(t[3], "torque");
  EXPECT_EQ(t[4], "N m");
  EXPECT_EQ(t[5], "0.08");
  EXPECT_EQ(t[6], "discrete");
  EXPECT_EQ(t[7], "7");
  EXPECT_EQ(t[8], "-12.1845");
  EXPECT_EQ(t[9], "16.3059");
  EXPECT_EQ(t[10], "NULL");  // the ball-beam has no phi
  EXPECT_EQ(t[11], "NULL");  // no saturation
  EXPECT_EQ(t[12], "2000");
  EXPECT_EQ(t[13], "1.999");
  EXPECT_EQ(t[14], "tau80");
  EXPECT_EQ(db.integer("SELECT count(*) FROM trial_params WHERE trial_id = 1"), 7);
  EXPECT_EQ(db.text("SELECT value FROM trial_params WHERE name = 'l1'"), "2.0");

  // Every sample, bit for bit.
  const char* columns[] = {"t",           "input",         "mv_cmd",          "mv",
                           "x",           "psi",           "x_dot",           "psi_dot",
                           "perceived_x", "perceived_psi", "perceived_x_dot", "perceived_psi_dot"};
  for (const char* col : columns) {
    const auto v = db.doubles(std::string("SELECT ") + col + " FROM samples ORDER BY step");
    ASSERT_EQ(v.size(), fed.size()) << col;
    for (std::size_t k = 0; k < fed.size(); ++k) {
      const sim::StepRecord& r = fed[k];
      const std::string name = col;
      double want = 0;
      if (name == "t") want = r.t;
      if (name == "input") want = r.input;
      if (name == "mv_cmd") want = r.mv_cmd;
      if (name == "mv") want = r.mv;
      const char* states[] = {"x", "psi", "x_dot", "psi_dot"};
      for (int i = 0; i < 4; ++i) {
        if (name == states[i]) want = r.state[i];
        if (name == std::string("perceived_") + states[i]) want = r.displayed[i];
      }
      ASSERT_EQ(std::memcmp(&v[k], &want, sizeof(double)), 0) << col << " at step " << k;
    }
  }
  EXPECT_EQ(db.integer("SELECT count(*) FROM samples WHERE phi IS NOT NULL OR perceived_phi IS "
                       "NOT NULL"),
            0);
  // Events in order, the countdown before the trial at session level.
  const auto ev = db.rows("SELECT kind, trial_id, payload_json FROM events ORDER BY event_id");
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_EQ(ev[0][0], "countdown");
  EXPECT_EQ(ev[0][1], "NULL");
  EXPECT_EQ(ev[0][2], "{\"seconds\":3}");
  EXPECT_EQ(ev[1][0], "start");
  EXPECT_EQ(ev[1][1], std::to_string(trial));
  const auto fr = db.rows("SELECT frame_index, dropped, interval_s FROM frames ORDER BY frame_id");
  ASSERT_EQ(fr.size(), 2u);
  EXPECT_EQ(fr[1][1], "1");
  EXPECT_EQ(fr[1][2], "0.034");
}

TEST(TrialStore, NegativeZeroAndNaNSurvive) {
  // REAL affinity would store -0.0 as the integer 0; SQLite stores NaN as NULL.
  const std::string path = testing::tempDb("signs");
  {
    auto store = openTrialStore(path);
    store->beginSession(testing::sessionInfo());
    store->beginTrial(testing::trialInfo(testing::ballTorqueConfig()));
    sim::StepRecord r;
    r.state = sim::State::Zero(4);
    r.displayed = sim::State::Zero(4);
    r.state[1] = -0.0;
    r.input = -0.0;
    r.mv = std::nan("");
    r.displayed[3] = -std::numeric_limits<double>::denorm_min();
    store->sample(r);
    store->endTrial({"aborted", 0, "", "", std::nullopt});
    store->endSession("aborted");
  }
  TrialReader reader(path);
  int n = 0;
  reader.forEachSample(1, [&](const StoredSample& s) {
    ++n;
    EXPECT_TRUE(std::signbit(s.state[1]));  // psi
    EXPECT_TRUE(std::signbit(s.input));
    EXPECT_TRUE(std::isnan(s.mv));
    EXPECT_EQ(s.perceived[4], -std::numeric_limits<double>::denorm_min());  // psi_dot
    EXPECT_FALSE(s.has_state[2]);  // the ball-beam has no phi
  });
  EXPECT_EQ(n, 1);
}

TEST(TrialStore, TheTrialRowExistsWhileItRuns) {
  const std::string path = testing::tempDb("running");
  auto store = openTrialStore(path);
  store->beginSession(testing::sessionInfo());
  const std::int64_t trial = store->beginTrial(testing::trialInfo(testing::ballTorqueConfig()));
  RawDb db(path);
  EXPECT_EQ(db.text("SELECT status FROM trials WHERE trial_id = " + std::to_string(trial)),
            "running");
  EXPECT_EQ(db.text("SELECT status FROM sessions"), "running");
}

TEST(TrialStore, SamplesAreCommittedWithoutBeingAsked) {
  // No flush, no end: the batch cadence alone puts samples in the file.
  const std::string path = testing::tempDb("cadence");
  auto store = testing::storeInATrial(path, 300);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  RawDb db(path);
  EXPECT_EQ(db.integer("SELECT count(*) FROM samples"), 300);
}

TEST(TrialStore, ClosingInsideATrialMarksItInterrupted) {
  const std::string path = testing::tempDb("abandon");
  testing::storeInATrial(path, 123);  // closed inside the trial
  RawDb db(path);
  const auto t = db.rows("SELECT status, outcome, n_samples, end_t, reason FROM trials")[0];
  EXPECT_EQ(t[0], "interrupted");
  EXPECT_EQ(t[1], "interrupted");
  EXPECT_EQ(t[2], "123");
  EXPECT_EQ(t[3], "0.122");
  EXPECT_NE(t[4].find("closed the database"), std::string::npos) << t[4];
  EXPECT_EQ(db.text("SELECT status FROM sessions"), "interrupted");
  EXPECT_EQ(db.integer("SELECT count(*) FROM samples"), 123);
}

TEST(TrialStore, ReopeningAppendsSessions) {
  const std::string path = testing::tempDb("append");
  for (int n = 1; n <= 3; ++n) {
    testing::storeOneFinishedTrial(path, 10, "S01", n);
  }
  RawDb db(path);
  EXPECT_EQ(db.integer("SELECT count(*) FROM sessions"), 3);
  EXPECT_EQ(db.integer("SELECT count(DISTINCT uuid) FROM sessions"), 3);
  EXPECT_EQ(db.integer("SELECT count(*) FROM subjects"), 1);
  EXPECT_EQ(db.integer("SELECT count(*) FROM samples"), 30);
}

TEST(TrialStore, CallsOutOfOrderAreRefused) {
  const std::string path = testing::tempDb("order");
  auto store = openTrialStore(path);
  sim::StepRecord r;
  r.state = sim::State::Zero(4);
  EXPECT_THROW(store->sample(r), std::logic_error);
  EXPECT_THROW(store->beginTrial(testing::trialInfo(testing::ballTorqueConfig())),
               std::logic_error);
  store->beginSession(testing::sessionInfo());
  EXPECT_THROW(store->beginSession(testing::sessionInfo()), std::logic_error);
  store->beginTrial(testing::trialInfo(testing::ballTorqueConfig()));
  r.step = 5;
  store->sample(r);
  EXPECT_THROW(store->sample(r), std::logic_error);                // the same step twice
  EXPECT_THROW(store->endSession("completed"), std::logic_error);  // trial still open
  store->endTrial({"aborted", 0.005, "test", "", std::nullopt});
  EXPECT_THROW(store->endSession("finished"), std::invalid_argument);
  store->endSession("aborted");
}

TEST(TrialStore, AProtocolDigestThatDoesNotMatchIsRefused) {
  auto store = openTrialStore(testing::tempDb("digest"));
  auto s = testing::sessionInfo();
  s.protocol_sha256 = std::string(64, '0');
  EXPECT_THROW(store->beginSession(s), std::invalid_argument);
}

TEST(TrialStore, AConfigThatCannotRunIsRefusedAtBeginTrial) {
  auto store = openTrialStore(testing::tempDb("badconfig"));
  store->beginSession(testing::sessionInfo());
  sim::TrialConfig c = testing::ballTorqueConfig();
  c.gains = {{"Pphi", 1.0}};  // the ball-beam has no phi
  EXPECT_THROW(store->beginTrial(testing::trialInfo(c)), sim::SpecError);
}

// ---- files that cannot be used ----

std::string openError(const std::string& path) {
  return testing::errorText<DatabaseError>([&] { openTrialStore(path); }, "<opened>");
}

TEST(TrialStoreErrors, NotADatabase) {
  const std::string path = testing::tempDb("text");
  std::ofstream(path) << "subject,trial\nS01,1\n";
  const std::string e = openError(path);
  EXPECT_NE(e.find("not a balancelab database"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos);
  EXPECT_EQ(testing::readFile(path), "subject,trial\nS01,1\n");  // untouched
}

TEST(TrialStoreErrors, AnotherProgramsSqliteFile) {
  const std::string path = testing::tempDb("foreign");
  sqlite3* db = nullptr;
  sqlite3_open(path.c_str(), &db);
  sqlite3_exec(db, "CREATE TABLE photos (id INTEGER PRIMARY KEY)", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  const std::string e = openError(path);
  EXPECT_NE(e.find("not a balancelab database"), std::string::npos) << e;
  EXPECT_NE(e.find("application_id 0x00000000"), std::string::npos) << e;
}

TEST(TrialStoreErrors, ANewerSchemaVersion) {
  const std::string path = testing::tempDb("newer");
  openTrialStore(path).reset();
  sqlite3* db = nullptr;
  sqlite3_open(path.c_str(), &db);
  sqlite3_exec(db, "PRAGMA user_version = 7", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  const std::string e = openError(path);
  EXPECT_NE(e.find("newer balancelab (schema version 7; this balancelab reads up to " +
                   std::to_string(kSchemaVersion) + ")"),
            std::string::npos)
      << e;
}

TEST(TrialStoreErrors, InUseByAnotherWriter) {
  const std::string path = testing::tempDb("inuse");
  auto first = openTrialStore(path);
  const std::string e = openError(path);
  EXPECT_NE(e.find("in use by another balancelab process (pid " + std::to_string(::getpid())),
            std::string::npos)
      << e;
}

TEST(TrialStoreErrors, AReadOnlyFile) {
  const std::string path = testing::tempDb("readonly");
  {
    auto store = openTrialStore(path);
    store->beginSession(testing::sessionInfo());
    store->endSession("completed");
  }
  const std::string before = testing::readFile(path);
  ASSERT_EQ(::chmod(path.c_str(), 0444), 0);
  const std::string e = testing::runUnprivileged([&] { return openError(path); });
  EXPECT_NE(e.find("read-only (no write permission for this user)"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos);
  EXPECT_EQ(testing::readFile(path), before);
  ::chmod(path.c_str(), 0644);
}

TEST(TrialStoreErrors, ADirectory) {
  const std::string e = openError(::testing::TempDir());
  EXPECT_NE(e.find("is a directory"), std::string::npos) << e;
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::data
