// The session's state machine with the real database (data/trial_store.h on a SQLite file):
// a session with a pause and an aborted (and repeated) trial, and a session aborted midway,
// read back with data/trial_reader.h.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <functional>

#include "data/trial_reader.h"
#include "data/trial_store.h"
#include "protocols/headless_runner.h"
#include "protocols/protocol_parser.h"
#include "protocols/session.h"
#include "tests/data/stored_outcomes.h"

namespace balance::protocols {
namespace {
namespace BALANCE_UNITY_ID {

const std::string kText =
    "[study]\nname = \"db\"\nversion = \"1\"\n"
    "[defaults]\nplant = \"stick-cart\"\nactuation = \"force\"\nparams = { l = 1.0 }\n"
    "duration = 2.0\ncountdown = 1.0\nfeedback = 0.5\nrest = 0.25\ninitial = { phi = 0.05 }\n"
    "model = { gains = { P = 1.2, D = 0.2 }, reaction_delay = 0.08 }\n"
    "[[blocks]]\nname = \"one\"\n"
    "[[blocks.conditions]]\nname = \"a\"\n[[blocks.conditions]]\nname = \"b\"\nvisual_delay = "
    "0.02\n";

std::string dbPath(const std::string& name) {
  const std::string p =
      ::testing::TempDir() + "session_db_" + std::to_string(::getpid()) + "_" + name;
  for (const char* s : {"", "-wal", "-shm", ".lock"}) std::remove((p + s).c_str());
  return p;
}

SessionInfo info() {
  SessionInfo i;
  i.subject = "S01";
  i.seed = 3;
  i.protocol_text = kText;
  i.input_source = "model";
  i.mode = "headless";
  i.started_utc = "2026-12-13T00:00:00Z";
  return i;
}

using Names = std::vector<std::string>;
using testing::outcomesOf;
using testing::statusesOf;

// A session of kText with the model subject into a new database at `path`: begun at 0 s, at
// 1 s in trial 1's countdown, then driven by `drive`; the store is flushed after it.
void recordSession(const std::string& path, const std::function<void(Session&)>& drive) {
  const auto p = parseProtocol(kText, "db.toml");
  ASSERT_TRUE(p.protocol.has_value());
  auto store = data::openTrialStore(path);
  SessionOptions o;
  o.model_subject = true;
  Session s(*p.protocol, info(), *store, o);
  s.begin(0.0);
  s.advance(1.0);
  drive(s);
  store->flush();
}

std::vector<std::string> kinds(const std::vector<data::EventRow>& es,
                               std::optional<std::int64_t> trial) {
  std::vector<std::string> k;
  for (const auto& e : es) {
    if (e.trial_id == trial) k.push_back(e.kind);
  }
  return k;
}

TEST(SessionWithDatabase, PauseAbortAndRepeatAreRecorded) {
  const std::string path = dbPath("pause.db");
  ASSERT_NO_FATAL_FAILURE(recordSession(path, [](Session& s) {
    for (int i = 0; i < 400; ++i) s.stepModel();
    ASSERT_TRUE(s.abortTrial(1.4, "subject looked away"));
    s.requestPause(1.5);  // between trials (in feedback): takes effect after the rest
    s.advance(2.0);
    EXPECT_EQ(s.trial()->phase(), TrialPhase::Rest);
    s.advance(2.2);
    ASSERT_EQ(s.phase(), SessionPhase::Paused);
    ASSERT_TRUE(s.resume(30.0));
    runHeadless(s, {});
    ASSERT_EQ(s.status(), "completed");
  }));
  data::TrialReader reader(path);
  const auto sessions = reader.sessions();
  ASSERT_EQ(statusesOf(sessions), Names{"completed"});
  EXPECT_EQ(sessions[0].study, "db");
  const auto trials = reader.trials();
  // a (aborted), b, a again
  ASSERT_EQ(outcomesOf(trials), (Names{"aborted", "succeeded", "succeeded"}));
  EXPECT_EQ(trials[0].condition_name, "a");
  EXPECT_EQ(trials[0].reason, "subject looked away");
  EXPECT_DOUBLE_EQ(trials[0].survival_s.value_or(-1), 0.4);
  EXPECT_EQ(trials[0].n_samples.value_or(-1), 400);
  EXPECT_EQ(trials[1].condition_name, "b");
  EXPECT_EQ(trials[1].n_samples.value_or(-1), 2000);
  EXPECT_EQ(trials[2].condition_name, "a");
  EXPECT_NE(trials[2].seed, trials[0].seed);  // a repeat has its own seed
  const auto events = reader.events(sessions[0].id);
  EXPECT_EQ(kinds(events, trials[0].id), (std::vector<std::string>{"countdown", "start", "abort"}));
  EXPECT_EQ(kinds(events, trials[1].id),
            (std::vector<std::string>{"countdown", "start", "success"}));
  const auto between = kinds(events, std::nullopt);
  for (const char* k : {"session_start", "block_start", "feedback", "rest", "pause_requested",
                        "pause", "resume", "block_end", "session_end"}) {
    EXPECT_NE(std::find(between.begin(), between.end(), k), between.end()) << k;
  }
  const auto pause =
      std::find_if(events.begin(), events.end(), [](const auto& e) { return e.kind == "pause"; });
  ASSERT_NE(pause, events.end());
  EXPECT_DOUBLE_EQ(pause->t,
                   2.15);  // the aborted trial's feedback (0.5 s) and rest (0.25 s) after 1.4 s
  for (const char* s : {"", "-wal", "-shm", ".lock"}) std::remove((path + s).c_str());
}

TEST(SessionWithDatabase, AbortedSessionKeepsWhatWasRecorded) {
  const std::string path = dbPath("abort.db");
  ASSERT_NO_FATAL_FAILURE(recordSession(path, [](Session& s) {
    while (s.acceptsSteps()) s.stepModel();
    s.advance(3.0);   // trial 1 ends at 3 s (countdown 1 s + 2 s)
    s.advance(4.75);  // feedback, rest, countdown: trial 2 runs
    for (int i = 0; i < 250; ++i) s.stepModel();
    s.abortSession(5.0, "power cut announced");
  }));
  data::TrialReader reader(path);
  EXPECT_EQ(statusesOf(reader.sessions()), Names{"aborted"});
  const auto trials = reader.trials();
  ASSERT_EQ(outcomesOf(trials), (Names{"succeeded", "aborted"}));
  EXPECT_EQ(trials[0].n_samples.value_or(-1), 2000);
  EXPECT_EQ(trials[1].n_samples.value_or(-1), 250);
  EXPECT_EQ(trials[1].reason, "session aborted: power cut announced");
  for (const char* s : {"", "-wal", "-shm", ".lock"}) std::remove((path + s).c_str());
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::protocols
