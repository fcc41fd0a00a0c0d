#include "data/check.h"

#include "data/database.h"
#include "data/identifications.h"
#include "data/reaction_trials.h"

namespace balance::data {

CheckReport checkDatabase(const std::string& path) {
  Database d = openDatabase(path, OpenMode::Inspect);
  Db& db = *d.db;
  CheckReport r;
  r.path = path;
  r.live_writer = d.live_writer;
  r.schema_version = static_cast<int>(db.queryInt("PRAGMA user_version", "reading the version"));
  {
    Statement q(db, "PRAGMA integrity_check");
    while (q.step("checking integrity")) r.integrity.push_back(q.columnText(0));
  }
  {
    Statement q(db, "PRAGMA foreign_key_check");
    while (q.step("checking foreign keys")) ++r.foreign_key_violations;
  }
  for (const char* table : {"studies", "subjects", "sessions", "trials", "trial_params", "samples",
                            "frames", "events"}) {
    r.counts[table] = db.queryInt(std::string("SELECT count(*) FROM ") + table, "counting rows");
  }
  if (hasReactionTrials(db)) {  // schema version 3
    r.counts["reaction_trials"] =
        db.queryInt("SELECT count(*) FROM reaction_trials", "counting rows");
  }
  if (hasIdentifications(db)) {  // schema version 2
    r.counts["identifications"] =
        db.queryInt("SELECT count(*) FROM identifications", "counting rows");
  }
  for (auto [table, out] :
       {std::pair{"sessions", &r.sessions_by_status}, std::pair{"trials", &r.trials_by_status}}) {
    Statement q(db, std::string("SELECT status, count(*) FROM ") + table + " GROUP BY status");
    while (q.step("counting by status")) (*out)[q.columnText(0)] = q.columnInt(1);
  }
  r.dropped_samples =
      db.queryInt("SELECT coalesce(sum(dropped_samples), 0) FROM sessions", "counting drops");
  r.dropped_frames =
      db.queryInt("SELECT coalesce(sum(dropped_frames), 0) FROM sessions", "counting drops");
  Statement q(db,
              "SELECT trial_id, session_id, trial_index, status, coalesce(end_t, (SELECT max(t) "
              "FROM samples s WHERE s.trial_id = t.trial_id)), (SELECT count(*) FROM samples s "
              "WHERE s.trial_id = t.trial_id), reason FROM trials t WHERE status IN "
              "('interrupted', 'running') ORDER BY trial_id");
  while (q.step("listing unfinished trials")) {
    UnfinishedTrial u;
    u.trial_id = q.columnInt(0);
    u.session_id = q.columnInt(1);
    u.trial_index = static_cast<int>(q.columnInt(2));
    u.status = q.columnText(3);
    u.end_t = q.columnOptDouble(4);
    u.samples = q.columnInt(5);
    u.reason = q.columnText(6);
    r.unfinished.push_back(u);
  }
  return r;
}

}  // namespace balance::data
