// Schema versions 2 and 3 (data/database.h): a new file has the identifications and
// reaction_trials tables; a version-2 file (without reaction_trials, user_version 2) is
// migrated by a writer to the new file's table. Version 2: a version-1
// file (version 2's file without it, and user_version 1: exactly what version 1 created, as
// data/schema.sql is version 1's tables unchanged) is read as it is by every reader, never
// written, and migrated only when opened for writing, to the same table a new file has; the
// stored rows come back through the reader and the export.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>

#include "data/database.h"
#include "data/export.h"
#include "data/identifications.h"
#include "data/trial_reader.h"
#include "data/trial_store.h"
#include "tests/data/csv_reader.h"
#include "tests/data/store_fixtures.h"

namespace balance::data {
namespace {
namespace BALANCE_UNITY_ID {

std::string oneTrialFile(const std::string& name) {
  const std::string path = testing::tempDb(name);
  testing::storeOneFinishedTrial(path, 300);
  return path;
}

void exec(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK) << sql;
  sqlite3_close(db);
}

// What version 1 wrote: the file without version 2's table, marked version 1.
std::string versionOneFile(const std::string& name) {
  const std::string path = oneTrialFile(name);
  exec(path,
       "DROP INDEX identifications_by_trial; DROP TABLE identifications; DROP TABLE "
       "reaction_trials; PRAGMA user_version = 1; PRAGMA wal_checkpoint(TRUNCATE)");
  return path;
}

// What version 2 wrote: the file without version 3's table, marked version 2.
std::string versionTwoFile(const std::string& name) {
  const std::string path = oneTrialFile(name);
  exec(path,
       "DROP TABLE reaction_trials; PRAGMA user_version = 2; PRAGMA wal_checkpoint(TRUNCATE)");
  return path;
}

std::string ddl(const std::string& path, const std::string& table = "identifications") {
  testing::RawDb db(path);
  std::string s;
  for (const auto& r : db.rows("SELECT type, name, sql FROM sqlite_schema WHERE tbl_name = '" +
                               table + "' ORDER BY name"))
    s += r[0] + " " + r[1] + ": " + r[2] + "\n";
  return s;
}

std::string digestOf(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

TEST(SchemaVersion2, ANewFileHasTheIdentificationsTable) {
  const std::string path = oneTrialFile("schema_new");
  testing::RawDb db(path);
  EXPECT_EQ(db.integer("PRAGMA user_version"), 3);
  EXPECT_EQ(kSchemaVersion, 3);
  EXPECT_EQ(db.integer("SELECT count(*) FROM sqlite_schema WHERE name = 'identifications'"), 1);
  EXPECT_EQ(db.integer("SELECT count(*) FROM sqlite_schema WHERE name = 'reaction_trials'"), 1);
}

TEST(SchemaVersion3, AWriterMigratesAVersion2FileToTheNewFilesTable) {
  const std::string fresh = oneTrialFile("schema3_fresh");
  const std::string old = versionTwoFile("schema_v2_write");
  EXPECT_EQ(ddl(old, "reaction_trials"), "");
  {
    TrialReader reader(old, OpenMode::Inspect);  // a reader: read as it is, no rows
    EXPECT_TRUE(reader.reactionTrials({reader.trials().at(0).id}).empty());
  }
  openDatabase(old, OpenMode::Write);
  testing::RawDb db(old);
  EXPECT_EQ(db.integer("PRAGMA user_version"), 3);
  EXPECT_EQ(db.text("PRAGMA integrity_check"), "ok");
  EXPECT_EQ(db.integer("SELECT count(*) FROM trials"), 1);
  EXPECT_NE(ddl(fresh, "reaction_trials"), "");
  EXPECT_EQ(ddl(old, "reaction_trials"), ddl(fresh, "reaction_trials"));
  EXPECT_EQ(ddl(old), ddl(fresh));  // version 2's table untouched
}

TEST(SchemaVersion2, AVersion1FileIsReadAsItIsAndNeverWrittenByAReader) {
  const std::string path = versionOneFile("schema_v1_read");
  const std::string before = digestOf(path);
  {
    TrialReader reader(path);
    ASSERT_EQ(reader.trials().size(), 1u);
    EXPECT_TRUE(reader.identifications({reader.trials()[0].id}).empty());
    EXPECT_EQ(schemaVersion(reader.db()), 1);
  }
  {
    TrialReader inspect(path, OpenMode::Inspect);
    EXPECT_FALSE(hasIdentifications(inspect.db()));
  }
  // The export of a version-1 file: identifications.csv with its header and no row.
  const std::string dir = testing::tempDb("schema_v1_export_dir");
  std::filesystem::remove_all(dir);
  TrialReader reader(path);
  ExportOptions o;
  o.out_dir = dir;
  const ExportReport r = exportDatabase(reader, path, o);
  EXPECT_EQ(r.identifications, 0);
  const testing::Csv csv = testing::parseCsv(testing::readFile(dir + "/identifications.csv"));
  EXPECT_TRUE(csv.rows.empty());
  EXPECT_EQ(csv.header.front(), "trial_id");
  EXPECT_EQ(schemaVersion(reader.db()), 1);
  EXPECT_EQ(digestOf(path), before);  // not one byte changed
  std::filesystem::remove_all(dir);
}

TEST(SchemaVersion2, AWriterMigratesAVersion1FileToTheNewFilesTable) {
  const std::string fresh = oneTrialFile("schema_fresh");
  const std::string old = versionOneFile("schema_v1_write");
  EXPECT_EQ(ddl(old), "");
  openDatabase(old, OpenMode::Write);
  testing::RawDb db(old);
  EXPECT_EQ(db.integer("PRAGMA user_version"), 3);
  EXPECT_EQ(db.text("PRAGMA integrity_check"), "ok");
  EXPECT_EQ(db.integer("SELECT count(*) FROM trials"), 1);  // the old rows stay
  EXPECT_NE(ddl(fresh), "");
  EXPECT_EQ(ddl(old), ddl(fresh));
}

TEST(SchemaVersion2, AStoredIdentificationComesBackThroughTheReaderAndTheExport) {
  const std::string path = versionOneFile("schema_roundtrip");
  std::int64_t trial = 0;
  {
    TrialReader reader(path);
    trial = reader.trials().at(0).id;
  }
  IdentificationRow row;
  row.trial_id = trial;
  row.method = "identify/1";
  row.model = "pd";
  row.input_path = "model";
  row.quality = "ok";
  row.tau_s = 0.0612345678901234;
  row.tau_s_lo = 0.055;
  row.gains_json = R"([{"name":"Px","value":-12.1}])";
  row.noise_order = 2;
  row.replicates = 200;
  row.chart_verdict = "stable";
  {
    Database d = openDatabase(path, OpenMode::Write);  // migrates, then stores
    EXPECT_GT(insertIdentification(*d.db, row), 0);
  }
  TrialReader reader(path);
  const auto back = reader.identifications({trial});
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].tau_s, row.tau_s);  // bit for bit
  EXPECT_FALSE(back[0].tau_s_hi.has_value());
  EXPECT_EQ(back[0].noise_order, 2);
  EXPECT_EQ(back[0].gains_json, row.gains_json);
  EXPECT_FALSE(back[0].created_utc.empty());
  const std::string dir = testing::tempDb("schema_roundtrip_dir");
  std::filesystem::remove_all(dir);
  ExportOptions o;
  o.out_dir = dir;
  exportDatabase(reader, path, o);
  const testing::Csv csv = testing::parseCsv(testing::readFile(dir + "/identifications.csv"));
  ASSERT_EQ(csv.rows.size(), 1u);
  const auto col = [&](const std::string& name) {
    for (std::size_t i = 0; i < csv.header.size(); ++i) {
      if (csv.header[i] == name) return csv.rows[0][i];
    }
    return std::string("<no column>");
  };
  EXPECT_EQ(std::stod(col("tau_s")), *row.tau_s);
  EXPECT_EQ(col("tau_s_hi"), "");
  EXPECT_EQ(col("quality"), "ok");
  EXPECT_EQ(col("trial_id"), std::to_string(trial));
  std::filesystem::remove_all(dir);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::data
