#include "data/recovery.h"

#include <cstdio>
#include <optional>
#include <vector>

namespace balance::data {

namespace {

constexpr const char* kTrialReason =
    "the recording process ended during the trial (killed, crashed or lost power); every "
    "committed sample is kept";
constexpr const char* kSessionReason =
    "the recording process ended during the session (killed, crashed or lost power)";

struct Interrupted {
  std::int64_t trial_id;
  std::int64_t session_id;
  std::int64_t samples;
  std::optional<double> end_t;
};

}  // namespace

RecoveryReport recoverInterrupted(Db& db) {
  RecoveryReport r;
  if (db.queryInt("SELECT count(*) FROM sessions WHERE status = 'running'",
                  "looking for "
                  "interrupted sessions") == 0 &&
      db.queryInt("SELECT count(*) FROM trials WHERE status = 'running'",
                  "looking for "
                  "interrupted trials") == 0) {
    return r;
  }
  Transaction tx(db);
  std::vector<Interrupted> trials;
  {
    Statement q(db,
                "SELECT trial_id, session_id, (SELECT count(*) FROM samples s WHERE s.trial_id = "
                "t.trial_id), (SELECT max(s.t) FROM samples s WHERE s.trial_id = t.trial_id) "
                "FROM trials t WHERE status = 'running' ORDER BY trial_id");
    while (q.step("reading interrupted trials")) {
      trials.push_back({q.columnInt(0), q.columnInt(1), q.columnInt(2), q.columnOptDouble(3)});
    }
  }
  Statement mark(db,
                 "UPDATE trials SET status = 'interrupted', outcome = 'interrupted', end_t = ?1, "
                 "n_samples = ?2, reason = ?3, ended_utc = (SELECT last_activity_utc FROM "
                 "sessions WHERE session_id = ?4) WHERE trial_id = ?5");
  for (const auto& t : trials) {
    mark.bind(1, t.end_t).bind(2, t.samples).bind(3, kTrialReason).bind(4, t.session_id);
    mark.bind(5, t.trial_id).run("marking a trial interrupted");
    r.samples += t.samples;
  }
  r.trials = static_cast<int>(trials.size());
  Statement sessions(db,
                     "UPDATE sessions SET status = 'interrupted', ended_utc = last_activity_utc, "
                     "status_reason = ?1 WHERE status = 'running'");
  sessions.bind(1, kSessionReason).run("marking sessions interrupted");
  r.sessions = static_cast<int>(db.changes());
  tx.commit("committing the recovery");

  // Usually a killed process left its session running; a writer that failed (a full disk)
  // marks its session failed but may not have managed to mark its trial.
  std::string s = db.path() + ": recovered ";
  if (r.sessions > 0) {
    s += std::to_string(r.sessions) + (r.sessions == 1 ? " session" : " sessions") +
         " left unfinished by a process that ended (killed or crashed)";
  } else {
    s += "what a session that ended with an error left unfinished";
  }
  if (trials.size() == 1) {
    char when[64] = "before its first sample";
    if (trials[0].end_t) std::snprintf(when, sizeof(when), "at t = %.3f s", *trials[0].end_t);
    s += ": trial " + std::to_string(trials[0].trial_id) + " marked interrupted " + when + ", " +
         std::to_string(trials[0].samples) + " samples kept";
  } else if (!trials.empty()) {
    s += ": " + std::to_string(trials.size()) + " trials marked interrupted, " +
         std::to_string(r.samples) + " samples kept";
  }
  r.summary = s;
  return r;
}

}  // namespace balance::data
