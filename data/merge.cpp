#include "data/merge.h"

#include <sys/stat.h>

#include <stdexcept>

#include "data/trial_reader.h"

namespace balance::data {

namespace {

// The columns of `table` but `excluded`, comma-separated, each prefixed with `prefix`: the
// copy follows the schema itself, so a column added later cannot be forgotten here.
std::string columnsOf(Db& db, const std::string& table, std::initializer_list<const char*> excluded,
                      const std::string& prefix = "") {
  Statement q(db, "SELECT name FROM pragma_table_info(?1, 'main')");
  q.bind(1, table);
  std::string out;
  while (q.step("reading the schema")) {
    const std::string name = q.columnText(0);
    bool skip = false;
    for (const char* e : excluded) skip = skip || name == e;
    if (!skip) out += (out.empty() ? "" : ", ") + prefix + name;
  }
  return out;
}

bool sameFile(const std::string& a, const std::string& b) {
  struct stat sa {};
  struct stat sb {};
  return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev &&
         sa.st_ino == sb.st_ino;
}

struct SourceSession {
  std::int64_t id;
  std::string uuid, study, study_version, subject, fields_json;
  int number;
  std::string status;
  std::int64_t trials, samples;
};

class Merger {
 public:
  Merger(Db& db, std::string source, MergeReport& report)
      : db_(db), source_(std::move(source)), report_(report) {}

  void run() {
    // A version-1 source has no identifications; the target, opened to write, has the table.
    src_identifications_ = db_.hasTable("identifications", "src");
    // Reaction trials: schema version 3 (data/schema_reaction.sql).
    src_reaction_trials_ = db_.hasTable("reaction_trials", "src");
    std::vector<SourceSession> sessions;
    {
      Statement q(db_,
                  "SELECT s.session_id, s.uuid, st.name, st.version, sj.code, sj.fields_json, "
                  "s.session_number, s.status, (SELECT count(*) FROM src.trials t WHERE "
                  "t.session_id = s.session_id), (SELECT count(*) FROM src.samples x JOIN "
                  "src.trials t USING (trial_id) WHERE t.session_id = s.session_id) FROM "
                  "src.sessions s JOIN src.studies st USING (study_id) JOIN src.subjects sj USING "
                  "(subject_id) ORDER BY s.session_id");
      while (q.step("reading " + source_ + "'s sessions")) {
        sessions.push_back({q.columnInt(0), q.columnText(1), q.columnText(2), q.columnText(3),
                            q.columnText(4), q.columnText(5), static_cast<int>(q.columnInt(6)),
                            q.columnText(7), q.columnInt(8), q.columnInt(9)});
      }
    }
    for (const SourceSession& s : sessions) mergeSession(s);
  }

 private:
  MergeConflict conflict(const std::string& kind, const SourceSession& s, std::int64_t target,
                         const std::string& detail) {
    return {kind, source_, s.id, target, s.uuid, s.study, s.subject, s.number, detail};
  }

  void mergeSession(const SourceSession& s) {
    if (s.status == "running") {
      report_.conflicts.push_back(conflict("still_running", s, 0,
                                           "session " + std::to_string(s.id) + " of " + source_ +
                                               " is still being recorded: merge it after it ends"));
      return;
    }
    {
      Statement q(db_,
                  "SELECT session_id, status, (SELECT count(*) FROM main.trials t WHERE "
                  "t.session_id = s.session_id), (SELECT count(*) FROM main.samples x JOIN "
                  "main.trials t USING (trial_id) WHERE t.session_id = s.session_id) FROM "
                  "main.sessions s WHERE uuid = ?1");
      q.bind(1, s.uuid);
      if (q.step("looking for the session")) {
        const std::int64_t existing = q.columnInt(0);
        if (q.columnText(1) == s.status && q.columnInt(2) == s.trials &&
            q.columnInt(3) == s.samples) {
          ++report_.duplicates;
        } else {
          report_.conflicts.push_back(
              conflict("same_uuid_different_content", s, existing,
                       "session " + s.uuid + " is already merged (as " + std::to_string(existing) +
                           ", " + q.columnText(1) + ", " + std::to_string(q.columnInt(3)) +
                           " samples) and " + source_ + " holds a different copy (" + s.status +
                           ", " + std::to_string(s.samples) + " samples): kept the first"));
        }
        return;
      }
    }
    {
      Statement q(db_,
                  "SELECT s.session_id FROM main.sessions s JOIN main.studies st USING (study_id) "
                  "JOIN main.subjects sj USING (subject_id) WHERE st.name = ?1 AND st.version = "
                  "?2 AND sj.code = ?3 AND s.session_number = ?4");
      q.bind(1, s.study).bind(2, s.study_version).bind(3, s.subject).bind(4, s.number);
      while (q.step("looking for the subject's sessions")) {
        report_.conflicts.push_back(conflict(
            "same_claim", s, q.columnInt(0),
            "subject " + s.subject + " session " + std::to_string(s.number) + " of study '" +
                s.study + "' is both session " + std::to_string(q.columnInt(0)) +
                " and the session from " + source_ + " (uuid " + s.uuid + "): both kept"));
      }
    }
    copySession(s);
  }

  void copySession(const SourceSession& s) {
    Transaction tx(db_);
    Statement study(db_, "INSERT OR IGNORE INTO main.studies (name, version) VALUES (?1, ?2)");
    study.bind(1, s.study).bind(2, s.study_version).run("merging a study");
    const std::int64_t study_id =
        lookup("SELECT study_id FROM main.studies WHERE name = ?1 AND version = ?2", s.study,
               s.study_version);
    Statement subject(db_,
                      "INSERT OR IGNORE INTO main.subjects (study_id, code, fields_json) VALUES "
                      "(?1, ?2, ?3)");
    subject.bind(1, study_id).bind(2, s.subject).bind(3, s.fields_json).run("merging a subject");
    Statement sq(db_, "SELECT subject_id FROM main.subjects WHERE study_id = ?1 AND code = ?2");
    sq.bind(1, study_id).bind(2, s.subject);
    sq.step("merging a subject");
    const std::int64_t subject_id = sq.columnInt(0);

    const std::string cols = columnsOf(db_, "sessions", {"session_id", "study_id", "subject_id"});
    Statement ins(db_, "INSERT INTO main.sessions (study_id, subject_id, " + cols +
                           ") SELECT ?1, ?2, " + cols + " FROM src.sessions WHERE session_id = ?3");
    ins.bind(1, study_id).bind(2, subject_id).bind(3, s.id).run("merging a session");
    const std::int64_t session_id = db_.lastInsertId();

    db_.exec(
        "CREATE TEMP TABLE IF NOT EXISTS merge_trial_map (old INTEGER PRIMARY KEY, new "
        "INTEGER NOT NULL); DELETE FROM temp.merge_trial_map",
        "merging trials");
    const std::string tcols = columnsOf(db_, "trials", {"trial_id", "session_id"});
    const std::string pcols = columnsOf(db_, "trial_params", {"trial_id"});
    const std::string xcols = columnsOf(db_, "samples", {"trial_id"});
    Statement trials(db_,
                     "SELECT trial_id FROM src.trials WHERE session_id = ?1 ORDER BY trial_id");
    Statement tins(db_, "INSERT INTO main.trials (session_id, " + tcols + ") SELECT ?1, " + tcols +
                            " FROM src.trials WHERE trial_id = ?2");
    Statement pins(db_, "INSERT INTO main.trial_params (trial_id, " + pcols + ") SELECT ?1, " +
                            pcols + " FROM src.trial_params WHERE trial_id = ?2");
    Statement xins(db_, "INSERT INTO main.samples (trial_id, " + xcols + ") SELECT ?1, " + xcols +
                            " FROM src.samples WHERE trial_id = ?2 ORDER BY step");
    Statement map(db_, "INSERT INTO temp.merge_trial_map (old, new) VALUES (?1, ?2)");
    trials.bind(1, s.id);
    std::vector<std::int64_t> old_ids;
    while (trials.step("reading trials")) old_ids.push_back(trials.columnInt(0));
    for (const std::int64_t old : old_ids) {
      tins.bind(1, session_id).bind(2, old).run("merging a trial");
      const std::int64_t id = db_.lastInsertId();
      map.bind(1, old).bind(2, id).run("merging a trial");
      pins.bind(1, id).bind(2, old).run("merging trial parameters");
      xins.bind(1, id).bind(2, old).run("merging samples");
      report_.samples_added += db_.changes();
      ++report_.trials_added;
    }
    for (const char* table : {"events", "frames"}) {
      const std::string id_col = std::string(table) == "events" ? "event_id" : "frame_id";
      const std::string c = columnsOf(db_, table, {id_col.c_str(), "session_id", "trial_id"});
      const std::string ce =
          columnsOf(db_, table, {id_col.c_str(), "session_id", "trial_id"}, "e.");
      Statement q(db_, "INSERT INTO main." + std::string(table) + " (session_id, trial_id, " + c +
                           ") SELECT ?1, m.new, " + ce + " FROM src." + table +
                           " e LEFT JOIN temp.merge_trial_map m ON m.old = e.trial_id WHERE "
                           "e.session_id = ?2 ORDER BY e." +
                           id_col);
      q.bind(1, session_id).bind(2, s.id).run(std::string("merging ") + table);
    }
    if (src_reaction_trials_) {
      // A reaction trial's row follows its trial to its new id.
      const std::string c = columnsOf(db_, "reaction_trials", {"trial_id"});
      const std::string cr = columnsOf(db_, "reaction_trials", {"trial_id"}, "r.");
      Statement q(db_, "INSERT INTO main.reaction_trials (trial_id, " + c + ") SELECT m.new, " +
                           cr +
                           " FROM src.reaction_trials r JOIN temp.merge_trial_map m ON m.old = "
                           "r.trial_id ORDER BY r.trial_id");
      q.run("merging reaction trials");
    }
    if (src_identifications_) {
      // A trial's identifications follow it, in their order, to its new id.
      const std::string c = columnsOf(db_, "identifications", {"identification_id", "trial_id"});
      const std::string ci =
          columnsOf(db_, "identifications", {"identification_id", "trial_id"}, "i.");
      Statement q(db_, "INSERT INTO main.identifications (trial_id, " + c + ") SELECT m.new, " +
                           ci +
                           " FROM src.identifications i JOIN temp.merge_trial_map m ON m.old = "
                           "i.trial_id ORDER BY i.identification_id");
      q.run("merging identifications");
      report_.identifications_added += db_.changes();
    }
    tx.commit("committing the merged session");
    ++report_.sessions_added;
  }

  std::int64_t lookup(const std::string& sql, const std::string& a, const std::string& b) {
    Statement q(db_, sql);
    q.bind(1, a).bind(2, b);
    q.step("merging");
    return q.columnInt(0);
  }

  Db& db_;
  std::string source_;
  MergeReport& report_;
  bool src_identifications_ = false;
  bool src_reaction_trials_ = false;
};

}  // namespace

MergeReport mergeDatabases(const std::vector<std::string>& sources, const std::string& target,
                           const OpenOptions& options) {
  for (const std::string& src : sources) {
    if (sameFile(src, target)) {
      throw std::invalid_argument(src + " is the output database itself: give another --out");
    }
  }
  // Each source is recognised (and recovered, if a killed writer left it) before anything is
  // written to the target.
  for (const std::string& src : sources) TrialReader check(src, OpenMode::Read, options);

  Database out = openDatabase(target, OpenMode::Write, options);
  Db& db = *out.db;
  MergeReport report;
  report.target = target;
  for (const std::string& src : sources) {
    Statement attach(db, "ATTACH DATABASE ?1 AS src");
    attach.bind(1, src).run("attaching " + src);
    try {
      Merger(db, src, report).run();
    } catch (...) {
      db.exec("DETACH DATABASE src", "detaching " + src);
      throw;
    }
    db.exec("DETACH DATABASE src", "detaching " + src);
  }
  return report;
}

}  // namespace balance::data
