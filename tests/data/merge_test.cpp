// Merging databases from several machines: every session arrives whole, the same session
// twice is kept once, clashing claims are reported and nothing is overwritten.

#include "data/merge.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "data/database.h"
#include "data/identifications.h"
#include "data/replay.h"
#include "data/trial_store.h"
#include "tests/data/store_fixtures.h"

namespace balance::data {
namespace {
namespace BALANCE_UNITY_ID {

using testing::RawDb;

// A machine's database: `sessions` one-trial sessions of `subject`, numbered from `first`.
std::string machine(const std::string& name, const std::string& subject, int first, int sessions,
                    long steps) {
  const std::string path = testing::tempDb(name);
  auto store = openTrialStore(path);
  for (int n = first; n < first + sessions; ++n) {
    store->beginSession(testing::sessionInfo(subject, n));
    store->event({0, "countdown", "{}"});
    store->beginTrial(testing::trialInfo(testing::ballTorqueConfig(), 1));
    testing::runModel(testing::ballTorqueConfig(), *store, steps);
    store->frame({0, 0.0167, 0, 0.0167, false});
    store->event({0.5, "note", "{\"n\":" + std::to_string(n) + "}"});
    store->endTrial({"timed_out", steps * 1e-3, "", "", std::nullopt});
    store->endSession("completed");
  }
  return path;
}

TEST(Merge, SessionsFromTwoMachinesArriveWhole) {
  const std::string a = machine("merge_a", "S01", 1, 2, 300);
  const std::string b = machine("merge_b", "S02", 1, 1, 400);
  const std::string out = testing::tempDb("merge_out");
  const MergeReport r = mergeDatabases({a, b}, out);
  EXPECT_EQ(r.sessions_added, 3);
  EXPECT_EQ(r.trials_added, 3);
  EXPECT_EQ(r.samples_added, 300 * 2 + 400);
  EXPECT_EQ(r.duplicates, 0);
  EXPECT_TRUE(r.conflicts.empty());
  RawDb m(out);
  EXPECT_EQ(m.text("PRAGMA integrity_check"), "ok");
  EXPECT_EQ(m.integer("SELECT count(*) FROM pragma_foreign_key_check"), 0);
  EXPECT_EQ(m.integer("SELECT count(*) FROM samples"), 1000);
  EXPECT_EQ(m.integer("SELECT count(*) FROM subjects"), 2);
  EXPECT_EQ(m.integer("SELECT count(*) FROM studies"), 1);
  EXPECT_EQ(m.integer("SELECT count(*) FROM events"), 6);
  EXPECT_EQ(m.integer("SELECT count(*) FROM frames"), 3);
  EXPECT_EQ(m.integer("SELECT count(*) FROM trial_params"), 3 * 7);
  // Events keep their order and their trial (renumbered); session events stay session events.
  EXPECT_EQ(m.text("SELECT group_concat(kind || ':' || coalesce(trial_id, '-'), ' ') FROM (SELECT "
                   "* FROM events ORDER BY event_id)"),
            "countdown:- note:1 countdown:- note:2 countdown:- note:3");
  // Same uuids and provenance as in the sources.
  RawDb src(b);
  EXPECT_EQ(m.text("SELECT uuid FROM sessions WHERE session_id = 3"),
            src.text("SELECT uuid FROM sessions"));
  EXPECT_EQ(m.text("SELECT protocol_sha256 FROM sessions WHERE session_id = 3"),
            src.text("SELECT protocol_sha256 FROM sessions"));
  // Samples are the same numbers: the merged trial replays bit for bit.
  TrialReader reader(out);
  EXPECT_TRUE(replayTrial(reader, 3).bit_identical);
  EXPECT_EQ(replayTrial(reader, 3).steps_compared, 400);
}

// A stored identification of `trial` (data/identifications.h), told apart by its tau_s.
void identify(const std::string& db, std::int64_t trial, double tau_s, const std::string& model) {
  Database d = openDatabase(db, OpenMode::Write);
  IdentificationRow row;
  row.trial_id = trial;
  row.method = "identify/1";
  row.model = model;
  row.input_path = "model";
  row.quality = "ok";
  row.tau_s = tau_s;
  insertIdentification(*d.db, row);
}

TEST(Merge, IdentificationsFollowTheirTrialsToTheirNewIds) {
  const std::string a = machine("merge_ident_a", "S01", 1, 2, 100);
  const std::string b = machine("merge_ident_b", "S02", 1, 1, 100);
  identify(a, 2, 0.11, "pd");
  identify(a, 2, 0.12, "pd-lag");  // the same trial again: both rows, in order
  identify(b, 1, 0.21, "pd");      // b's trial 1 becomes trial 3
  const std::string out = testing::tempDb("merge_ident_out");
  const MergeReport r = mergeDatabases({a, b}, out);
  EXPECT_EQ(r.identifications_added, 3);
  RawDb m(out);
  EXPECT_EQ(m.text("SELECT group_concat(trial_id || ':' || model || ':' || tau_s, ' ') FROM "
                   "(SELECT * FROM identifications ORDER BY identification_id)"),
            "2:pd:0.11 2:pd-lag:0.12 3:pd:0.21");
  EXPECT_EQ(m.integer("SELECT count(*) FROM pragma_foreign_key_check"), 0);
  // Merged again: the sessions are known, nothing (and no identification) is added twice.
  EXPECT_EQ(mergeDatabases({a, b}, out).identifications_added, 0);
  EXPECT_EQ(m.integer("SELECT count(*) FROM identifications"), 3);
}

TEST(Merge, TheSameSessionTwiceIsKeptOnce) {
  const std::string a = machine("merge_twice", "S01", 1, 2, 100);
  const std::string copy = ::testing::TempDir() + "balancelab_merge_twice_copy.db";
  std::filesystem::copy_file(a, copy, std::filesystem::copy_options::overwrite_existing);
  const std::string out = testing::tempDb("merge_twice_out");
  const MergeReport first = mergeDatabases({a, copy}, out);
  EXPECT_EQ(first.sessions_added, 2);
  EXPECT_EQ(first.duplicates, 2);
  EXPECT_TRUE(first.conflicts.empty());
  const MergeReport again = mergeDatabases({a}, out);  // into the existing output
  EXPECT_EQ(again.sessions_added, 0);
  EXPECT_EQ(again.duplicates, 2);
  RawDb m(out);
  EXPECT_EQ(m.integer("SELECT count(*) FROM sessions"), 2);
  EXPECT_EQ(m.integer("SELECT count(*) FROM samples"), 200);
}

TEST(Merge, TwoSessionsClaimingTheSameSubjectAndNumberAreReportedAndBothKept) {
  const std::string a = machine("merge_claim_a", "S07", 1, 1, 100);
  const std::string b = machine("merge_claim_b", "S07", 1, 1, 150);  // another S07 session 1
  const std::string out = testing::tempDb("merge_claim_out");
  const MergeReport r = mergeDatabases({a, b}, out);
  EXPECT_EQ(r.sessions_added, 2);
  ASSERT_EQ(r.conflicts.size(), 1u);
  EXPECT_EQ(r.conflicts[0].kind, "same_claim");
  EXPECT_EQ(r.conflicts[0].source, b);
  EXPECT_EQ(r.conflicts[0].target_session_id, 1);
  EXPECT_NE(r.conflicts[0].detail.find("subject S07 session 1"), std::string::npos)
      << r.conflicts[0].detail;
  RawDb m(out);
  EXPECT_EQ(m.integer("SELECT count(*) FROM samples"), 250);
}

TEST(Merge, ACopyTakenMidSessionIsReportedAndTheFirstKept) {
  const std::string a = machine("merge_partial", "S01", 1, 1, 300);
  const std::string partial = testing::tempDb("merge_partial_copy");
  std::filesystem::copy_file(a, partial);
  {
    sqlite3* db = nullptr;
    sqlite3_open(partial.c_str(), &db);
    sqlite3_exec(
        db, "DELETE FROM samples WHERE step >= 200; UPDATE sessions SET status = 'interrupted'",
        nullptr, nullptr, nullptr);
    sqlite3_close(db);
  }
  const std::string out = testing::tempDb("merge_partial_out");
  const MergeReport r = mergeDatabases({a, partial}, out);
  EXPECT_EQ(r.sessions_added, 1);
  ASSERT_EQ(r.conflicts.size(), 1u);
  EXPECT_EQ(r.conflicts[0].kind, "same_uuid_different_content");
  RawDb m(out);
  EXPECT_EQ(m.integer("SELECT count(*) FROM samples"), 300);
  EXPECT_EQ(m.text("SELECT status FROM sessions"), "completed");
}

TEST(Merge, ASessionStillRecordingIsSkipped) {
  const std::string a = testing::tempDb("merge_live");
  auto live = openTrialStore(a);
  live->beginSession(testing::sessionInfo());
  live->beginTrial(testing::trialInfo(testing::ballTorqueConfig()));
  testing::runModel(testing::ballTorqueConfig(), *live, 50);
  live->flush();
  const std::string out = testing::tempDb("merge_live_out");
  const MergeReport r = mergeDatabases({a}, out);
  EXPECT_EQ(r.sessions_added, 0);
  ASSERT_EQ(r.conflicts.size(), 1u);
  EXPECT_EQ(r.conflicts[0].kind, "still_running");
}

TEST(Merge, RefusesToMergeIntoASource) {
  const std::string a = machine("merge_self", "S01", 1, 1, 10);
  EXPECT_THROW(mergeDatabases({a}, a), std::invalid_argument);
}

TEST(Merge, ANonDatabaseSourceStopsBeforeAnythingIsWritten) {
  const std::string a = machine("merge_good", "S01", 1, 1, 10);
  const std::string bad = testing::tempDb("merge_bad");
  std::ofstream(bad) << "not a database";
  const std::string out = testing::tempDb("merge_bad_out");
  EXPECT_THROW(mergeDatabases({a, bad}, out), DatabaseError);
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::data
