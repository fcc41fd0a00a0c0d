// export check: sound files pass, a running or interrupted trial is listed, damage is found;
// the check itself changes nothing.

#include "data/check.h"

#include <gtest/gtest.h>

#include <fstream>

#include "data/database.h"
#include "data/trial_store.h"
#include "tests/data/store_fixtures.h"

namespace balance::data {
namespace {
namespace BALANCE_UNITY_ID {

std::string oneSession(const std::string& name, long steps) {
  const std::string path = testing::tempDb(name);
  auto store = openTrialStore(path);
  store->beginSession(testing::sessionInfo());
  store->beginTrial(testing::trialInfo(testing::ballTorqueConfig(60)));
  testing::runModel(testing::ballTorqueConfig(60), *store, steps);
  store->endTrial({"timed_out", steps * 1e-3, "", "", std::nullopt});
  store->endSession("completed");
  return path;
}

TEST(Check, ASoundFile) {
  const std::string path = oneSession("check_ok", 500);
  const CheckReport r = checkDatabase(path);
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.schema_version, kSchemaVersion);
  EXPECT_EQ(r.counts.at("identifications"), 0);
  EXPECT_EQ(r.counts.at("samples"), 500);
  EXPECT_EQ(r.counts.at("trials"), 1);
  EXPECT_EQ(r.trials_by_status.at("ended"), 1);
  EXPECT_EQ(r.sessions_by_status.at("completed"), 1);
  EXPECT_TRUE(r.unfinished.empty());
  EXPECT_FALSE(r.live_writer);
}

TEST(Check, ListsARunningTrialAndTheLiveWriter) {
  const std::string path = testing::tempDb("check_live");
  auto store = testing::storeInATrial(path, 250);
  store->flush();
  const CheckReport r = checkDatabase(path);
  EXPECT_TRUE(r.live_writer);
  ASSERT_EQ(r.unfinished.size(), 1u);
  EXPECT_EQ(r.unfinished[0].status, "running");
  EXPECT_EQ(r.unfinished[0].samples, 250);
  EXPECT_DOUBLE_EQ(r.unfinished[0].end_t.value_or(-1), 0.249);
}

TEST(Check, ChangesNothingInAFileLeftByADeadWriter) {
  const std::string path = oneSession("check_dead", 100);
  {
    sqlite3* db = nullptr;
    sqlite3_open(path.c_str(), &db);
    sqlite3_exec(db, "UPDATE trials SET status = 'running'; UPDATE sessions SET status = 'running'",
                 nullptr, nullptr, nullptr);
    sqlite3_close(db);
  }
  const CheckReport r = checkDatabase(path);
  EXPECT_FALSE(r.live_writer);
  ASSERT_EQ(r.unfinished.size(), 1u);
  EXPECT_EQ(r.unfinished[0].status, "running");
  testing::RawDb db(path);
  EXPECT_EQ(db.text("SELECT status FROM trials"), "running");  // check does not recover
}

TEST(Check, FindsDamage) {
  const std::string path = oneSession("check_damaged", 20000);
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(4096 * 40 + 100);
    const std::string junk(2000, '\x5a');
    f.write(junk.data(), static_cast<std::streamsize>(junk.size()));
  }
  bool damaged = false;
  try {
    const CheckReport r = checkDatabase(path);
    damaged = !r.ok();
    EXPECT_NE(r.integrity.at(0), "ok");
  } catch (const DatabaseError& e) {
    damaged = true;  // too damaged to read the counts: a DatabaseError naming the file
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
  EXPECT_TRUE(damaged);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::data
