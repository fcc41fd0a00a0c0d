// The trial state machine on its own: every transition, with times given by the test (the
// machine owns no clock) and checked to be the exact deadlines.

#include "protocols/trial_machine.h"

#include <gtest/gtest.h>

#include <cmath>

namespace balance::protocols {
namespace {
namespace BALANCE_UNITY_ID {

TrialTiming timing(double countdown, double feedback, double rest) {
  TrialTiming t;
  t.countdown = countdown;
  t.feedback = feedback;
  t.rest = rest;
  return t;
}

TEST(TrialMachine, RunsThroughEveryPhaseAtExactDeadlines) {
  TrialStateMachine m(timing(3.0, 2.0, 1.0));
  EXPECT_EQ(m.phase(), TrialPhase::Ready);
  EXPECT_TRUE(std::isinf(m.deadline()));
  m.update(100.0);  // nothing happens before start
  EXPECT_EQ(m.phase(), TrialPhase::Ready);

  ASSERT_TRUE(m.start(10.0));
  EXPECT_EQ(m.phase(), TrialPhase::Countdown);
  EXPECT_DOUBLE_EQ(m.deadline(), 13.0);
  m.update(12.999);
  EXPECT_EQ(m.phase(), TrialPhase::Countdown);
  m.update(13.25);  // noticed late (a frame later): running still began at 13
  EXPECT_EQ(m.phase(), TrialPhase::Running);
  EXPECT_DOUBLE_EQ(m.phaseStart(), 13.0);
  EXPECT_TRUE(std::isinf(m.deadline()));  // running ends only by finish() or abort()
  m.update(1e9);
  EXPECT_EQ(m.phase(), TrialPhase::Running);

  ASSERT_TRUE(m.finish(TrialOutcome::Fell, 20.0));
  EXPECT_EQ(m.outcome(), TrialOutcome::Fell);
  EXPECT_EQ(m.phase(), TrialPhase::Feedback);
  m.update(25.0);  // past feedback (22) and rest (23) in one call
  EXPECT_EQ(m.phase(), TrialPhase::Done);

  const auto& ts = m.transitions();
  ASSERT_EQ(ts.size(), 5u);
  const TrialPhase to[] = {TrialPhase::Countdown, TrialPhase::Running, TrialPhase::Feedback,
                           TrialPhase::Rest, TrialPhase::Done};
  const double at[] = {10.0, 13.0, 20.0, 22.0, 23.0};
  for (std::size_t i = 0; i < ts.size(); ++i) {
    EXPECT_EQ(ts[i].to, to[i]) << i;
    EXPECT_DOUBLE_EQ(ts[i].at, at[i]) << i;
    if (i > 0) {
      EXPECT_EQ(ts[i].from, ts[i - 1].to);
    }
  }
  EXPECT_FALSE(m.start(30.0));  // a trial runs once
}

TEST(TrialMachine, ZeroLengthPhasesArePassedThroughButRecorded) {
  TrialStateMachine m(timing(0.0, 0.0, 0.0));
  ASSERT_TRUE(m.start(5.0));
  EXPECT_EQ(m.phase(), TrialPhase::Running);
  ASSERT_TRUE(m.finish(TrialOutcome::Succeeded, 7.5));
  EXPECT_EQ(m.phase(), TrialPhase::Done);
  EXPECT_EQ(m.transitions().size(), 5u);
  EXPECT_DOUBLE_EQ(m.transitions().back().at, 7.5);
}

TEST(TrialMachine, AbortDuringCountdownAndRunning) {
  TrialStateMachine a(timing(3.0, 1.0, 1.0));
  a.start(0.0);
  ASSERT_TRUE(a.abort(1.0));
  EXPECT_EQ(a.outcome(), TrialOutcome::Aborted);
  EXPECT_EQ(a.phase(), TrialPhase::Feedback);
  EXPECT_DOUBLE_EQ(a.deadline(), 2.0);

  TrialStateMachine b(timing(3.0, 1.0, 1.0));
  b.start(0.0);
  b.update(4.0);
  ASSERT_EQ(b.phase(), TrialPhase::Running);
  ASSERT_TRUE(b.abort(4.5));
  EXPECT_EQ(b.outcome(), TrialOutcome::Aborted);
  b.update(6.5);
  EXPECT_EQ(b.phase(), TrialPhase::Done);
}

TEST(TrialMachine, RefusesTransitionsThatDoNotExist) {
  TrialStateMachine m(timing(1.0, 1.0, 1.0));
  EXPECT_FALSE(m.abort(0.0));                       // no trial yet
  EXPECT_FALSE(m.finish(TrialOutcome::Fell, 0.0));  // not running
  m.start(0.0);
  EXPECT_FALSE(m.finish(TrialOutcome::Fell, 0.5));  // still counting down
  m.update(1.0);
  EXPECT_FALSE(m.finish(TrialOutcome::Aborted, 2.0));  // aborted only via abort()
  EXPECT_FALSE(m.finish(TrialOutcome::None, 2.0));
  ASSERT_TRUE(m.finish(TrialOutcome::TimedOut, 2.0));
  EXPECT_FALSE(m.abort(2.5));  // decided: feedback cannot be aborted
  EXPECT_EQ(m.outcome(), TrialOutcome::TimedOut);
  EXPECT_FALSE(m.finish(TrialOutcome::Fell, 2.6));
}

TEST(TrialMachine, Names) {
  EXPECT_EQ(phaseName(TrialPhase::Countdown), "countdown");
  EXPECT_EQ(outcomeName(TrialOutcome::TimedOut), "timed_out");
  EXPECT_EQ(outcomeName(TrialOutcome::Succeeded), "succeeded");
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::protocols
