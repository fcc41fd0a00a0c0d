// The staircase driven by scripted outcomes: every level, reversal and the threshold are
// worked out by hand from the rule as protocols/staircase.h states it.

#include "protocols/staircase.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace balance::protocols {
namespace {
namespace BALANCE_UNITY_ID {

constexpr double kTol = 1e-12;  // levels are sums of a few decimal steps

StaircaseSpec delaySpec() {
  StaircaseSpec s;
  s.parameter = "visual_delay";
  s.start = 0.0;
  s.steps = {0.04, 0.02, 0.01};
  s.down = 1;
  s.up = 1;
  s.harder_increases = true;
  s.min = 0.0;
  s.max = 0.2;
  s.stop_reversals = 6;
  s.estimate_last = 4;
  return s;
}

std::vector<bool> outcomes(const std::string& script) {
  std::vector<bool> v;
  for (char c : script) v.push_back(c == 'S');
  return v;
}

// Records `script`'s outcomes one by one: before each, the staircase is not done and sets the
// level levels[i] (to kTol).
void expectLevels(Staircase& st, const std::vector<double>& levels, const std::string& script) {
  const std::vector<bool> out = outcomes(script);
  ASSERT_EQ(levels.size(), out.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    ASSERT_FALSE(st.done()) << "trial " << i + 1;
    EXPECT_NEAR(st.level(), levels[i], kTol) << "trial " << i + 1;
    st.record(out[i]);
  }
}

TEST(Staircase, OneUpOneDownMovesExactlyByItsRule) {
  Staircase st(delaySpec());
  // S S S F F S F S F S, traced by hand:
  //  level  0.00 S -> +0.04 (first step, no reversal)
  //         0.04 S -> +0.04
  //         0.08 S -> +0.04
  //         0.12 F -> reversal 1 at 0.12, now steps of 0.02 -> 0.10
  //         0.10 F -> 0.08
  //         0.08 S -> reversal 2 at 0.08, steps of 0.01 -> 0.09
  //         0.09 F -> reversal 3 at 0.09 -> 0.08
  //         0.08 S -> reversal 4 -> 0.09;  0.09 F -> reversal 5 -> 0.08;  0.08 S -> reversal 6
  ASSERT_NO_FATAL_FAILURE(
      expectLevels(st, {0.0, 0.04, 0.08, 0.12, 0.10, 0.08, 0.09, 0.08, 0.09, 0.08}, "SSSFFSFSFS"));
  EXPECT_TRUE(st.done());  // 6 reversals
  const std::vector<double> rev = {0.12, 0.08, 0.09, 0.08, 0.09, 0.08};
  ASSERT_EQ(st.reversals().size(), rev.size());
  for (std::size_t i = 0; i < rev.size(); ++i) EXPECT_NEAR(st.reversals()[i], rev[i], kTol);
  // Mean of the last 4 reversals: (0.09 + 0.08 + 0.09 + 0.08) / 4.
  EXPECT_NEAR(st.estimate(), 0.085, kTol);
  const auto& h = st.history();
  EXPECT_FALSE(h[0].reversal);
  EXPECT_TRUE(h[3].reversal);
  EXPECT_EQ(h[3].step_direction, -1);
  EXPECT_FALSE(h[4].reversal);
  EXPECT_EQ(h[5].step_direction, +1);
}

TEST(Staircase, TwoDownOneUpOnADecreasingParameter) {
  StaircaseSpec s;
  s.parameter = "params.l";
  s.start = 1.0;
  s.steps = {0.2, 0.1};
  s.down = 2;
  s.up = 1;
  s.harder_increases = false;  // a shorter stick is harder
  s.min = 0.3;
  s.max = 1.5;
  s.max_trials = 10;
  s.estimate_last = 3;
  Staircase st(s);
  //  1.0 S (1 in a row)  1.0 S -> harder: 0.8   0.8 S   0.8 F -> reversal 1 at 0.8, steps of
  //  0.1: 0.9   0.9 S   0.9 S -> reversal 2 at 0.9: 0.8   0.8 S   0.8 S -> 0.7
  //  0.7 F -> reversal 3 at 0.7: 0.8   0.8 F -> 0.9
  ASSERT_NO_FATAL_FAILURE(
      expectLevels(st, {1.0, 1.0, 0.8, 0.8, 0.9, 0.9, 0.8, 0.8, 0.7, 0.8}, "SSSFSSSSFF"));
  EXPECT_TRUE(st.done());  // max_trials = 10
  EXPECT_NEAR(st.level(), 0.9, kTol);
  ASSERT_EQ(st.reversals().size(), 3u);
  EXPECT_NEAR(st.reversals()[0], 0.8, kTol);
  EXPECT_NEAR(st.reversals()[1], 0.9, kTol);
  EXPECT_NEAR(st.reversals()[2], 0.7, kTol);
  EXPECT_NEAR(st.estimate(), 0.8, kTol);
}

TEST(Staircase, AFailureBreaksARunOfSuccesses) {
  StaircaseSpec s = delaySpec();
  s.down = 3;
  s.stop_reversals = 0;
  s.max_trials = 20;
  Staircase st(s);
  // S S F: the failure steps easier (clamped at min 0) and restarts the run; then three
  // successes are needed again.
  for (bool o : outcomes("SSF")) st.record(o);
  EXPECT_NEAR(st.level(), 0.0, kTol);
  for (bool o : outcomes("SS")) st.record(o);
  EXPECT_NEAR(st.level(), 0.0, kTol);
  st.record(true);
  // The step harder reverses the (intended, clamped) easier step: reversal at 0, and the
  // step uses the second size.
  EXPECT_NEAR(st.level(), 0.02, kTol);
  ASSERT_EQ(st.reversals().size(), 1u);
  EXPECT_NEAR(st.reversals()[0], 0.0, kTol);
}

TEST(Staircase, LevelsStayWithinTheBounds) {
  StaircaseSpec s = delaySpec();
  s.stop_reversals = 0;
  s.max_trials = 12;
  Staircase st(s);
  for (int i = 0; i < 12; ++i) {
    EXPECT_GE(st.level(), s.min);
    EXPECT_LE(st.level(), s.max);
    st.record(true);
  }
  EXPECT_NEAR(st.level(), s.max, kTol);
  EXPECT_TRUE(st.reversals().empty());
  EXPECT_TRUE(std::isnan(st.estimate()));  // no reversal: no threshold
}

TEST(Staircase, StartIsClampedIntoTheBounds) {
  StaircaseSpec s = delaySpec();
  s.start = 0.5;
  EXPECT_NEAR(Staircase(s).level(), 0.2, kTol);
}

TEST(Staircase, RuleTexts) {
  int down = 0, up = 0;
  EXPECT_TRUE(parseStaircaseRule("1-up/1-down", down, up));
  EXPECT_EQ(down, 1);
  EXPECT_EQ(up, 1);
  EXPECT_TRUE(parseStaircaseRule("2-down/1-up", down, up));
  EXPECT_EQ(down, 2);
  EXPECT_EQ(up, 1);
  EXPECT_TRUE(parseStaircaseRule(" 1-up / 3-down ", down, up));
  EXPECT_EQ(down, 3);
  EXPECT_EQ(up, 1);
  for (const char* bad :
       {"", "2-down/2-down", "0-down/1-up", "11-down/1-up", "2down/1up", "2-down"}) {
    EXPECT_FALSE(parseStaircaseRule(bad, down, up)) << bad;
  }
  StaircaseSpec s;
  s.down = 2;
  s.up = 1;
  EXPECT_EQ(staircaseRuleName(s), "2-down/1-up");
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::protocols
