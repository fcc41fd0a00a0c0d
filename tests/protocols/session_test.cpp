// Sessions with an in-memory sink: the trial state machine's transitions as a session runs
// them (including abort and pause), what is recorded, the success criteria, scripted input,
// determinism, and the same session driven frame by frame (as the GUI does) and headless.

#include "protocols/session.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "protocols/headless_runner.h"
#include "protocols/memory_sink.h"
#include "protocols/protocol_parser.h"

namespace balance::protocols {
namespace {
namespace BALANCE_UNITY_ID {

// The stick of stick-critical-delay.toml with a model subject whose gains are stable for
// total delays below 0.12 s: every trial here survives its 2 s.
std::string text(const std::string& extra_defaults = "", const std::string& block_keys = "",
                 const std::string& model =
                     "model = { gains = { P = 1.2, D = 0.2 }, reaction_delay = 0.08 }\n") {
  return "[study]\nname = \"sess\"\nversion = \"3\"\n"
         "[defaults]\nplant = \"stick-cart\"\nactuation = \"force\"\nparams = { l = 1.0 }\n"
         "duration = 2.0\ncountdown = 1.0\nfeedback = 0.5\nrest = 0.25\n"
         "initial = { phi = 0.05 }\ninput.gain = 1.0\n" +
         model + extra_defaults +
         "[[blocks]]\nname = \"one\"\ninstructions = \"Read me\"\nbreak = 10.0\n" + block_keys +
         "[[blocks.conditions]]\nname = \"a\"\nvisual_delay = 0.0\n"
         "[[blocks.conditions]]\nname = \"b\"\nvisual_delay = 0.02\n"
         "[[blocks]]\nname = \"two\"\n[[blocks.conditions]]\nname = \"c\"\n";
}

Protocol parse(const std::string& t) {
  const auto r = parseProtocol(t, "sess.toml");
  std::string errors;
  for (const auto& d : r.diagnostics) errors += formatDiagnostic("sess.toml", d) + "\n";
  EXPECT_TRUE(r.protocol.has_value()) << errors;
  return r.protocol ? *r.protocol : Protocol{};
}

SessionInfo info(std::uint64_t seed = 5) {
  SessionInfo i;
  i.subject = "S01";
  i.seed = seed;
  i.input_source = "model";
  i.mode = "headless";
  return i;
}

SessionOptions modelOptions() {
  SessionOptions o;
  o.model_subject = true;
  o.utc_now = [] { return std::string("2026-12-13T00:00:00Z"); };
  return o;
}

// A session of `protocol_text`, seed 5, played by the model subject into a MemorySink.
struct ModelSession {
  explicit ModelSession(const std::string& protocol_text)
      : p(parse(protocol_text)), s(p, info(), sink, modelOptions()) {}
  // Begins it at 0 s and advances to 1 s: trial 1's countdown is over, the plant runs.
  Session& running() {
    s.begin(0.0);
    s.advance(1.0);
    return s;
  }
  const Protocol p;
  MemorySink sink;
  Session s;
};

const EventRecord* findEvent(const std::vector<EventRecord>& es, const std::string& kind,
                             int nth = 0) {
  for (const auto& e : es) {
    if (e.kind == kind && nth-- == 0) return &e;
  }
  return nullptr;
}

// The GUI's way: frames at 60 Hz; each frame advances the session and steps the physics up
// to the frame's time.
void driveByFrames(Session& s, double frame = 1.0 / 60.0) {
  double now = 0.0;
  s.begin(now);
  for (int f = 0; f < 100000 && !s.finished(); ++f) {
    now = f * frame;
    s.advance(now);
    while (s.acceptsSteps() && s.trial()->phaseStart() + s.simulation()->time() < now)
      s.stepModel();
    s.advance(now);
  }
}

TEST(Session, HeadlessRunRecordsTheWholeSession) {
  const Protocol p = parse(text());
  MemorySink sink;
  Session s(p, info(), sink, modelOptions());
  runHeadless(s, {});
  ASSERT_TRUE(s.finished());
  EXPECT_EQ(s.status(), "completed");
  EXPECT_EQ(sink.status, "completed");
  EXPECT_EQ(sink.session.study, "sess");
  EXPECT_EQ(sink.session.study_version, "3");
  EXPECT_EQ(sink.session.seed, 5u);
  EXPECT_EQ(nlohmann::json::parse(sink.session.schedule_json)["seed"], 5);
  ASSERT_EQ(sink.trials.size(), 3u);
  const char* names[] = {"a", "b", "c"};
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& t = sink.trials[i];
    EXPECT_TRUE(t.ended);
    EXPECT_EQ(t.info.index, static_cast<int>(i) + 1);
    EXPECT_EQ(t.info.condition_name, names[i]);
    EXPECT_EQ(t.samples.size(), 2000u);  // 2 s at 1 kHz
    EXPECT_EQ(t.result.outcome, "succeeded");
    EXPECT_DOUBLE_EQ(t.result.survival_s, 2.0);
    EXPECT_EQ(t.info.started_utc, "2026-12-13T00:00:00Z");
    EXPECT_TRUE(t.info.config.model_subject);
    EXPECT_EQ(t.info.config.seed, s.schedule().blocks[t.info.block - 1].trials[i < 2 ? i : 0].seed);
    ASSERT_EQ(t.events.size(), 3u);
    EXPECT_EQ(t.events[0].kind, "countdown");
    EXPECT_EQ(t.events[1].kind, "start");
    EXPECT_EQ(t.events[2].kind, "success");
    EXPECT_DOUBLE_EQ(t.events[2].t, 2.0);
  }
  EXPECT_NE(sink.trials[1].info.condition_json.find("\"visual_delay\":0.02"), std::string::npos);
  EXPECT_DOUBLE_EQ(sink.trials[1].info.config.visual_delay, 0.02);

  // Session time: countdown 1 s, trial 2 s, feedback 0.5 s, rest 0.25 s = 3.75 s a trial,
  // and a 10 s break after block one. The virtual clock gives the exact times.
  const auto& es = sink.session_events;
  const auto at = [&](const std::string& kind, int nth) {
    const EventRecord* e = findEvent(es, kind, nth);
    return e ? e->t : -1.0;
  };
  EXPECT_DOUBLE_EQ(at("instructions", 0), 0.0);
  EXPECT_DOUBLE_EQ(at("feedback", 0), 3.0);
  EXPECT_DOUBLE_EQ(at("rest", 0), 3.5);
  EXPECT_DOUBLE_EQ(at("feedback", 1), 6.75);
  EXPECT_DOUBLE_EQ(at("break", 0), 7.5);
  EXPECT_DOUBLE_EQ(at("break_end", 0), 17.5);
  EXPECT_DOUBLE_EQ(at("feedback", 2), 20.5);
  EXPECT_DOUBLE_EQ(at("session_end", 0), 21.25);
  EXPECT_EQ(es.front().kind, "session_start");
  EXPECT_EQ(es.back().kind, "session_end");
  ASSERT_EQ(s.results().size(), 3u);
  EXPECT_EQ(s.results()[2].block_name, "two");
}

TEST(Session, FrameByFrameDrivingRunsTheSameTrials) {
  const Protocol p = parse(text());
  MemorySink headless, frames;
  Session a(p, info(), headless, modelOptions());
  runHeadless(a, {});
  Session b(p, info(), frames, modelOptions());
  driveByFrames(b);
  ASSERT_TRUE(b.finished());
  ASSERT_EQ(frames.trials.size(), headless.trials.size());
  for (std::size_t i = 0; i < frames.trials.size(); ++i) {
    const auto& x = headless.trials[i];
    const auto& y = frames.trials[i];
    EXPECT_EQ(y.result.outcome, x.result.outcome);
    EXPECT_EQ(y.result.survival_s, x.result.survival_s);
    ASSERT_EQ(y.samples.size(), x.samples.size());
    for (std::size_t k = 0; k < x.samples.size(); ++k) {
      ASSERT_EQ(y.samples[k].state, x.samples[k].state) << "trial " << i << " step " << k;
    }
  }
  // Timed phases end at their deadlines even when noticed at the next frame: trial 2's
  // countdown began at the frame after trial 1's rest ended, and its running phase exactly
  // 1 s later.
  const EventRecord* fb = findEvent(frames.session_events, "feedback", 0);
  ASSERT_NE(fb, nullptr);
  EXPECT_GE(fb->t, 3.0);
  EXPECT_LT(fb->t, 3.0 + 1.0 / 60.0 + 1e-9);
}

TEST(Session, AbortedTrialIsLoggedAndRepeatedAtTheEndOfItsBlock) {
  ModelSession m(text());
  MemorySink& sink = m.sink;
  Session& s = m.running();  // countdown over
  ASSERT_TRUE(s.acceptsSteps());
  for (int i = 0; i < 300; ++i) s.stepModel();
  ASSERT_TRUE(s.abortTrial(1.3, "subject sneezed"));
  EXPECT_FALSE(s.acceptsSteps());
  ASSERT_EQ(sink.trials.size(), 1u);
  EXPECT_TRUE(sink.trials[0].ended);
  EXPECT_EQ(sink.trials[0].result.outcome, "aborted");
  EXPECT_DOUBLE_EQ(sink.trials[0].result.survival_s, 0.3);
  EXPECT_EQ(sink.trials[0].result.reason, "subject sneezed");
  EXPECT_EQ(sink.trials[0].samples.size(), 300u);
  const EventRecord* abort = findEvent(sink.trials[0].events, "abort");
  ASSERT_NE(abort, nullptr);
  EXPECT_DOUBLE_EQ(abort->t, 0.3);
  EXPECT_FALSE(s.abortTrial(1.4));  // in feedback now: nothing to abort

  runHeadless(s, {});
  ASSERT_EQ(sink.trials.size(), 4u);
  const auto& r = s.results();
  EXPECT_EQ(r[0].condition, "a");
  EXPECT_EQ(r[1].condition, "b");
  EXPECT_EQ(r[2].condition, "a");  // the repeat, still in block one
  EXPECT_EQ(r[2].block, 1);
  EXPECT_EQ(r[2].attempt, 1);
  EXPECT_EQ(r[2].outcome, "succeeded");
  EXPECT_EQ(r[2].seed, trialSeed(5, 1, 1, 1));
  EXPECT_NE(r[2].seed, r[0].seed);
  EXPECT_EQ(r[3].condition, "c");
}

TEST(Session, AbortedTrialIsNotRepeatedWhenTheBlockSaysSo) {
  const Protocol p = parse(text("", "repeat_aborted = false\n"));
  MemorySink sink;
  Session s(p, info(), sink, modelOptions());
  s.begin(0.0);
  ASSERT_TRUE(s.abortTrial(0.5));  // during the countdown
  EXPECT_EQ(sink.trials[0].result.outcome, "aborted");
  EXPECT_TRUE(sink.trials[0].samples.empty());
  runHeadless(s, {});
  ASSERT_EQ(s.results().size(), 3u);
  EXPECT_EQ(s.results()[1].condition, "b");
}

TEST(Session, AbortedSessionKeepsEverythingSoFar) {
  ModelSession m(text());
  MemorySink& sink = m.sink;
  Session& s = m.running();
  while (s.acceptsSteps()) s.stepModel();
  s.advance(3.0);
  s.advance(4.75);  // trial 2 running
  ASSERT_TRUE(s.acceptsSteps());
  for (int i = 0; i < 100; ++i) s.stepModel();
  s.abortSession(4.85, "fire alarm");
  EXPECT_TRUE(s.finished());
  EXPECT_EQ(s.status(), "aborted");
  EXPECT_EQ(sink.status, "aborted");
  ASSERT_EQ(sink.trials.size(), 2u);
  EXPECT_EQ(sink.trials[0].result.outcome, "succeeded");
  EXPECT_EQ(sink.trials[0].samples.size(), 2000u);
  EXPECT_TRUE(sink.trials[1].ended);
  EXPECT_EQ(sink.trials[1].result.outcome, "aborted");
  EXPECT_EQ(sink.trials[1].result.reason, "session aborted: fire alarm");
  EXPECT_EQ(sink.trials[1].samples.size(), 100u);
  EXPECT_EQ(sink.session_events.back().kind, "session_abort");
  EXPECT_FALSE(sink.in_trial);
}

TEST(Session, PauseTakesEffectBetweenTrials) {
  ModelSession m(text());
  MemorySink& sink = m.sink;
  Session& s = m.running();
  s.requestPause(1.5);  // during trial 1: pending
  EXPECT_TRUE(s.pausePending());
  while (s.acceptsSteps()) s.stepModel();
  s.advance(3.0);
  EXPECT_EQ(s.phase(), SessionPhase::Trial);  // feedback and rest still run
  s.advance(3.75);
  EXPECT_EQ(s.phase(), SessionPhase::Paused);
  EXPECT_EQ(s.waitingFor(), SessionWait::Resume);
  ASSERT_NE(s.trialInfo(), nullptr);
  EXPECT_EQ(s.trialInfo()->condition_name, "b");  // what comes next
  s.advance(500.0);
  EXPECT_EQ(s.phase(), SessionPhase::Paused);
  EXPECT_EQ(sink.trials.size(), 1u);  // trial 2 not begun
  ASSERT_TRUE(s.resume(600.0));
  EXPECT_EQ(sink.trials.size(), 2u);
  EXPECT_EQ(s.trial()->phase(), TrialPhase::Countdown);
  EXPECT_DOUBLE_EQ(s.trial()->phaseStart(), 600.0);
  // Requested during trial 1: recorded with that trial, at its sim time.
  const EventRecord* requested = findEvent(sink.trials[0].events, "pause_requested");
  ASSERT_NE(requested, nullptr);
  EXPECT_DOUBLE_EQ(requested->t, 0.0);  // no step yet at session time 1.5 (running began at 1)
  EXPECT_DOUBLE_EQ(findEvent(sink.session_events, "pause")->t, 3.75);
  EXPECT_DOUBLE_EQ(findEvent(sink.session_events, "resume")->t, 600.0);
  runHeadless(s, {});
  EXPECT_EQ(s.status(), "completed");
  EXPECT_EQ(s.results().size(), 3u);
}

TEST(Session, WithoutAutoStartInstructionsAndTrialsWaitForTheSubject) {
  const Protocol p = parse(text());
  MemorySink sink;
  SessionOptions o = modelOptions();
  o.auto_start = false;
  Session s(p, info(), sink, o);
  s.begin(0.0);
  EXPECT_EQ(s.phase(), SessionPhase::Instructions);
  EXPECT_EQ(s.instructions(), "Read me");
  s.advance(5.0);
  EXPECT_EQ(s.phase(), SessionPhase::Instructions);
  ASSERT_TRUE(s.acknowledge(5.0));
  EXPECT_EQ(s.trial()->phase(), TrialPhase::Ready);
  EXPECT_EQ(s.waitingFor(), SessionWait::Acknowledge);
  EXPECT_TRUE(sink.trials.empty());
  s.requestPause(5.5);  // in ready: at once
  EXPECT_EQ(s.phase(), SessionPhase::Paused);
  ASSERT_TRUE(s.resume(6.0));
  EXPECT_EQ(s.trial()->phase(), TrialPhase::Ready);  // still waits for the subject
  ASSERT_TRUE(s.acknowledge(7.0));
  EXPECT_EQ(s.trial()->phase(), TrialPhase::Countdown);
  EXPECT_DOUBLE_EQ(s.trial()->phaseStart(), 7.0);
  s.note(7.5, "subject adjusted the chair");
  EXPECT_EQ(sink.trials[0].events.back().kind, "note");
}

TEST(Session, HoldCriterionSucceedsWhenTheBoundsHeldLongEnough) {
  const Protocol p =
      parse(text("success = { mode = \"hold\", hold = 0.5, within = { phi = 0.01 } }\n",
                 "defaults.duration = 10.0\n"));
  MemorySink sink;
  Session s(p, info(), sink, modelOptions());
  runHeadless(s, {});
  const auto& t = sink.trials[0];
  EXPECT_EQ(t.result.outcome, "succeeded");
  const std::size_t n = t.samples.size();
  ASSERT_GT(n, 500u);
  ASSERT_LT(n, 10000u);
  EXPECT_DOUBLE_EQ(t.result.survival_s, n * 1e-3);
  // Sample k holds the state at t_k; the criterion looks at the state after each step, so
  // the 500 states t_{n-499} .. t_n were inside and t_{n-500} was not.
  for (std::size_t k = n - 499; k < n; ++k) EXPECT_LE(std::abs(t.samples[k].state[1]), 0.01) << k;
  EXPECT_GT(std::abs(t.samples[n - 500].state[1]), 0.01);
}

TEST(Session, HoldCriterionTimesOutAndFallsAreFalls) {
  const Protocol p =
      parse(text("success = { mode = \"hold\", hold = 0.5, within = { phi = 1e-9 } }\n"));
  MemorySink sink;
  Session s(p, info(), sink, modelOptions());
  runHeadless(s, {});
  EXPECT_EQ(sink.trials[0].result.outcome, "timed_out");
  EXPECT_DOUBLE_EQ(sink.trials[0].result.survival_s, 2.0);
  EXPECT_EQ(sink.trials[0].events.back().kind, "timeout");

  // A model 0.3 s slow: far beyond the 0.12 s its gains allow.
  const Protocol q =
      parse(text("", "defaults.duration = 30.0\n",
                 "model = { gains = { P = 1.2, D = 0.2 }, reaction_delay = 0.3 }\n"));
  MemorySink fall;
  Session f(q, info(), fall, modelOptions());
  runHeadless(f, {});
  EXPECT_EQ(fall.trials[0].result.outcome, "fell");
  EXPECT_EQ(fall.trials[0].result.reason, "stick fell");
  EXPECT_LT(fall.trials[0].result.survival_s, 30.0);
  EXPECT_EQ(fall.trials[0].events.back().kind, "fall");
}

TEST(Session, ScriptedInputIsHeldAtEachStep) {
  const Protocol p = parse(text());
  const InputScript script = InputScript::parse("t,u\n0.0,0.0\n0.25,0.5\n0.5,-0.25\n", "s.csv");
  MemorySink sink;
  SessionOptions o = modelOptions();
  o.model_subject = false;
  SessionInfo i = info();
  i.input_source = "script:s.csv";
  Session s(p, i, sink, o);
  HeadlessOptions h;
  h.script = &script;
  runHeadless(s, h);
  ASSERT_EQ(s.status(), "completed");
  const auto& t = sink.trials[0];
  EXPECT_FALSE(t.info.config.model_subject);
  ASSERT_GT(t.samples.size(), 600u);
  for (std::size_t k = 0; k < t.samples.size(); ++k) {
    const double expect = k < 250 ? 0.0 : (k < 500 ? 0.5 : -0.25);
    ASSERT_EQ(t.samples[k].input, expect) << k;
    ASSERT_EQ(t.samples[k].mv_cmd, expect * 1.0) << k;  // input.gain = 1 N
  }
}

TEST(Session, SameSeedSameSessionOtherSeedOtherJitter) {
  const Protocol p = parse(text("initial_jitter = { phi = 0.02 }\n"));
  MemorySink a, b, c;
  Session sa(p, info(11), a, modelOptions());
  Session sb(p, info(11), b, modelOptions());
  Session sc(p, info(12), c, modelOptions());
  runHeadless(sa, {});
  runHeadless(sb, {});
  runHeadless(sc, {});
  ASSERT_EQ(a.trials.size(), b.trials.size());
  for (std::size_t i = 0; i < a.trials.size(); ++i) {
    EXPECT_EQ(a.trials[i].info.config.seed, b.trials[i].info.config.seed);
    ASSERT_EQ(a.trials[i].samples.size(), b.trials[i].samples.size());
    for (std::size_t k = 0; k < a.trials[i].samples.size(); ++k) {
      ASSERT_EQ(a.trials[i].samples[k].state, b.trials[i].samples[k].state);
    }
  }
  const double phi_a = a.trials[0].samples[0].state[1];
  const double phi_c = c.trials[0].samples[0].state[1];
  EXPECT_NE(phi_a, phi_c);
  EXPECT_LE(std::abs(phi_a - 0.05), 0.02);
  EXPECT_LE(std::abs(phi_c - 0.05), 0.02);
  // The jittered initial state is part of the trial's config: the config alone replays it.
  const auto initial = a.trials[0].info.config.initial;
  ASSERT_EQ(initial.size(), 1u);
  EXPECT_EQ(initial[0].second, phi_a);
}

TEST(Session, RefusesSessionsThatCannotRun) {
  const Protocol no_model = parse(
      "[study]\nname = \"n\"\nversion = \"1\"\n[defaults]\nplant = "
      "\"reaction-wheel\"\n[[blocks]]\n");
  MemorySink sink;
  EXPECT_THROW(Session(no_model, info(), sink, modelOptions()), SessionError);
  EXPECT_NO_THROW(Session(no_model, info(), sink, SessionOptions{}));  // a person can play it

  Protocol fields = parse(text());
  fields.subject_fields = {"age"};
  EXPECT_THROW(Session(fields, info(), sink, modelOptions()), SessionError);
  SessionInfo with_age = info();
  with_age.subject_fields = {{"age", "31"}};
  EXPECT_NO_THROW(Session(fields, with_age, sink, modelOptions()));
  with_age.subject_fields.push_back({"shoe_size", "44"});
  EXPECT_THROW(Session(fields, with_age, sink, modelOptions()), SessionError);

  const Protocol latin = parse(text("", "order = \"latin_square\"\n"));
  SessionInfo anna = info();
  anna.subject = "anna";
  EXPECT_THROW(Session(latin, anna, sink, modelOptions()), SessionError);
  SessionOptions row = modelOptions();
  row.counterbalance = 1;
  Session s(latin, anna, sink, row);
  runHeadless(s, {});
  EXPECT_EQ(s.results()[0].condition, "b");  // row 1 of the 2-condition square: b, a
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::protocols
