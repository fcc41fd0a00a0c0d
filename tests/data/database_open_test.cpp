// Opening a database safely (data/database.h, data/writer_lock.h, data/database_create.h,
// data/health_check.h): one writer per file whatever the path, no empty or half-made file,
// writers refuse a damaged file, readers read what cannot be written and say what they could
// not recover.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <dirent.h>
#include <cstdio>
#include <fstream>
#include <functional>
#include <random>

#include "data/check.h"
#include "data/database.h"
#include "data/trial_reader.h"
#include "data/trial_store.h"
#include "tests/data/store_fixtures.h"

namespace balance::data {
namespace {
namespace BALANCE_UNITY_ID {

// Open options whose one-line notices go to `f`.
OpenOptions noticesTo(std::function<void(const std::string&)> f) {
  OpenOptions o;
  o.notice = std::move(f);
  return o;
}

std::string openError(const std::string& path, OpenMode mode = OpenMode::Write) {
  return testing::errorText<DatabaseError>(
      [&] { openDatabase(path, mode, noticesTo([](const std::string&) {})); }, "<opened>");
}

// A file with one finished session, and one left 'running' as by a killed writer.
std::string fileLeftByAKill(const std::string& name) {
  const std::string path = testing::tempDb(name);
  testing::storeOneFinishedTrial(path, 300);
  sqlite3* db = nullptr;
  sqlite3_open(path.c_str(), &db);
  sqlite3_exec(db, "UPDATE trials SET status = 'running'; UPDATE sessions SET status = 'running'",
               nullptr, nullptr, nullptr);
  sqlite3_close(db);
  return path;
}

std::vector<std::string> filesStartingWith(const std::string& dir, const std::string& prefix) {
  std::vector<std::string> out;
  DIR* d = ::opendir(dir.c_str());
  while (const dirent* e = d != nullptr ? ::readdir(d) : nullptr) {
    if (std::string(e->d_name).rfind(prefix, 0) == 0) out.emplace_back(e->d_name);
  }
  if (d != nullptr) ::closedir(d);
  return out;
}

// ---- one writer per file ----

TEST(WriterLock, ASymlinkMeetsTheSameLock) {
  const std::string path = testing::tempDb("lock_target");
  const std::string link = testing::tempDb("lock_symlink");
  ASSERT_EQ(::symlink(path.c_str(), link.c_str()), 0);
  auto writer = openTrialStore(path);
  writer->beginSession(testing::sessionInfo());
  writer->beginTrial(testing::trialInfo(testing::ballTorqueConfig()));
  testing::runModel(testing::ballTorqueConfig(), *writer, 100);
  writer->flush();
  // A second writer through the link is refused; a check through it sees the live writer.
  EXPECT_NE(openError(link).find("in use by another balancelab process"), std::string::npos);
  EXPECT_TRUE(checkDatabase(link).live_writer);
  // A reader through it does not "recover" the live session.
  {
    TrialReader reader(link, OpenMode::Read, noticesTo([](const std::string& s) {
                         ADD_FAILURE() << "unexpected notice: " << s;
                       }));
    EXPECT_TRUE(reader.liveWriter());
    EXPECT_EQ(reader.trials().at(0).status, "running");
  }
  testing::RawDb db(path);
  EXPECT_EQ(db.text("SELECT status FROM trials"), "running");
  std::remove(link.c_str());
}

TEST(WriterLock, AHardLinkMeetsTheSameLock) {
  const std::string path = testing::tempDb("lock_hard");
  const std::string hard = testing::tempDb("lock_hard_link");
  auto writer = openTrialStore(path);
  ASSERT_EQ(::link(path.c_str(), hard.c_str()), 0);
  EXPECT_NE(openError(hard).find("in use by another balancelab process (pid " +
                                 std::to_string(::getpid())),
            std::string::npos);
  EXPECT_TRUE(WriterLock::isHeldByOther(hard));
  std::remove(hard.c_str());
}

TEST(WriterLock, NoLockFileToDelete) {
  // The lock is on the database itself: nothing beside it that deleting would get round.
  const std::string path = testing::tempDb("lock_nofile");
  auto writer = openTrialStore(path);
  struct stat st {};
  EXPECT_NE(::stat((path + ".lock").c_str(), &st), 0);
  std::remove((path + ".lock").c_str());
  EXPECT_NE(openError(path).find("in use"), std::string::npos);
}

TEST(WriterLock, IsReleasedWhenTheWriterCloses) {
  const std::string path = testing::tempDb("lock_release");
  openTrialStore(path).reset();
  EXPECT_FALSE(WriterLock::isHeldByOther(path));
  EXPECT_EQ(openError(path), "<opened>");
}

// ---- no empty or half-made file ----

TEST(Create, AnEmptyFileIsRefusedAlikeByEveryCommand) {
  const std::string path = testing::tempDb("empty");
  std::ofstream(path).close();  // 0 bytes
  for (const OpenMode mode : {OpenMode::Write, OpenMode::Read, OpenMode::Inspect}) {
    const std::string e = openError(path, mode);
    EXPECT_NE(e.find(path + ": an empty file (0 bytes), not a balancelab database"),
              std::string::npos)
        << e;
  }
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_size, 0);  // left as it was
}

TEST(Create, TheFileAppearsWholeAndNoTemporaryFileIsLeft) {
  const std::string path = testing::tempDb("create_whole");
  openTrialStore(path).reset();
  testing::RawDb db(path);
  EXPECT_EQ(db.integer("PRAGMA application_id"), kApplicationId);
  EXPECT_EQ(db.integer("PRAGMA user_version"), kSchemaVersion);
  EXPECT_GT(db.integer("SELECT count(*) FROM sqlite_schema"), 8);
  const std::string base = path.substr(path.rfind('/') + 1);
  EXPECT_TRUE(filesStartingWith(::testing::TempDir(), base + ".creating-").empty());
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(
      st.st_mode & 0777, 0666 & ~[] {
        const mode_t m = ::umask(0);
        ::umask(m);
        return m;
      }());
}

TEST(Create, AnAbandonedTemporaryFileIsRemovedByTheNextCreation) {
  const std::string path = testing::tempDb("create_abandoned");
  const std::string stale = path + ".creating-AbC123";
  std::ofstream(stale) << "half a schema";  // its creator died: nobody holds its lock
  openTrialStore(path).reset();
  struct stat st {};
  EXPECT_NE(::stat(stale.c_str(), &st), 0);
  EXPECT_EQ(openError(path), "<opened>");
}

// ---- writers refuse a damaged file ----

TEST(Damage, AWriterRefusesADamagedFileAndWritesNothing) {
  const std::string path = testing::tempDb("damaged_writer");
  {
    auto store = openTrialStore(path);
    store->beginSession(testing::sessionInfo());
    store->beginTrial(testing::trialInfo(testing::ballTorqueConfig(60)));
    testing::runModel(testing::ballTorqueConfig(60), *store, 20000);
    store->endTrial({"timed_out", 20, "", "", std::nullopt});
    store->endSession("completed");
  }
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  {
    // 8 KiB of random bytes into the middle of the file (seeded).
    std::mt19937 rng(17);
    std::string junk(8192, '\0');
    for (char& c : junk) c = static_cast<char>(rng());
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(st.st_size / 2);
    f.write(junk.data(), static_cast<std::streamsize>(junk.size()));
  }
  const std::string before = testing::readFile(path);
  const std::string e = openError(path);
  EXPECT_TRUE(e.find(path + ": the database is damaged") != std::string::npos ||
              e.find(path + ": the database is corrupt") != std::string::npos)
      << e;
  EXPECT_EQ(e.find('\n'), std::string::npos);
  EXPECT_EQ(testing::readFile(path), before);  // nothing appended
}

// ---- read-only places ----

TEST(ReadOnly, AReadOnlyFileLeftByAKillIsReadAndSaysRecoveryWasNotPossible) {
  const std::string path = fileLeftByAKill("ro_file");
  ASSERT_EQ(::chmod(path.c_str(), 0444), 0);
  const std::string out = testing::runUnprivileged([&] {
    std::string notices;
    try {
      TrialReader reader(path, OpenMode::Read,
                         noticesTo([&](const std::string& s) { notices += s + "\n"; }));
      notices += "status " + reader.trials().at(0).status + "\n";
    } catch (const DatabaseError& e) {
      notices += std::string("error ") + e.what();
    }
    return notices;
  });
  ::chmod(path.c_str(), 0644);
  EXPECT_NE(
      out.find(path + ": recovery was not possible (the file is read-only): 1 session and 1 trial "
                      "left unfinished"),
      std::string::npos)
      << out;
  EXPECT_NE(out.find("status running"), std::string::npos) << out;
  testing::RawDb db(path);
  EXPECT_EQ(db.text("SELECT status FROM trials"), "running");  // nothing written
}

TEST(ReadOnly, AFolderThatCannotBeWrittenIsReadImmutable) {
  const std::string dir = ::testing::TempDir() + "balancelab_ro_dir_" + std::to_string(::getpid());
  ::mkdir(dir.c_str(), 0755);
  const std::string path = dir + "/lab.db";
  testing::storeOneFinishedTrial(path, 200);
  ASSERT_EQ(::chmod(dir.c_str(), 0555), 0);  // as an archive or a share mounted read-only
  const std::string out = testing::runUnprivileged([&] {
    std::string r;
    try {
      TrialReader reader(path);
      r += "trials " + std::to_string(reader.trials().size());
      std::int64_t n = 0;
      reader.forEachSample(reader.trials().at(0).id, [&](const StoredSample&) { ++n; });
      r += " samples " + std::to_string(n);
      const CheckReport c = checkDatabase(path);
      r += c.ok() ? " check ok" : " check damaged";
    } catch (const DatabaseError& e) {
      r += std::string(" error ") + e.what();
    }
    return r;
  });
  ::chmod(dir.c_str(), 0755);
  EXPECT_EQ(out, "trials 1 samples 200 check ok");
}

// ---- recovery after a writer that failed ----

TEST(Recovery, ATrialLeftRunningInAFailedSessionIsReportedAsSuch) {
  const std::string path = fileLeftByAKill("failed_session");
  {
    sqlite3* db = nullptr;
    sqlite3_open(path.c_str(), &db);
    sqlite3_exec(db, "UPDATE sessions SET status = 'failed'", nullptr, nullptr, nullptr);
    sqlite3_close(db);
  }
  std::string notice;
  openDatabase(path, OpenMode::Write, noticesTo([&](const std::string& s) { notice += s; }));
  EXPECT_EQ(notice.find("recovered 0 sessions"), std::string::npos) << notice;
  EXPECT_NE(notice.find("recovered what a session that ended with an error left unfinished: "
                        "trial 1 marked interrupted"),
            std::string::npos)
      << notice;
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::data
