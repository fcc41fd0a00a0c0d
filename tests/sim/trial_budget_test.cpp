// What a trial may cost (sim/trial_budget.h): the limits, which field is blamed, and the
// simulation's own guard, so no caller can ask for gigabytes of delay history.

#include "sim/trial_budget.h"

#include <gtest/gtest.h>

#include "sim/spec_error.h"
#include "sim/trial_config.h"

namespace balance::sim {
namespace {
namespace BALANCE_UNITY_ID {

TrialConfig stick(double dt, double duration) {
  TrialConfig c;  // stick on a cart, force, no model subject
  c.model_subject = false;
  c.dt = dt;
  c.duration = duration;
  return c;
}

TEST(TrialBudget, ALabTrialIsWithinEveryLimit) {
  TrialConfig c = stick(1e-3, 600.0);  // ten minutes at 1 kHz
  c.reaction_delay = 0.5;
  c.visual_delay = 0.2;
  EXPECT_FALSE(trialBudgetExcess(c));
  EXPECT_FALSE(trialBudgetExcess(stick(1e-5, 400.0)));  // 4e7 steps at 100 kHz
}

TEST(TrialBudget, StepsAreDurationOverDt) {
  // 20 s at dt = 1e-9 s: 2e10 steps; 20 s is a normal trial, so dt is at fault.
  const auto e = trialBudgetExcess(stick(1e-9, 20.0));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->field, BudgetField::Dt);
  EXPECT_NE(e->message.find("2e+10 physics steps"), std::string::npos) << e->message;
  EXPECT_NE(e->message.find("the limit is 5e+07 steps per trial"), std::string::npos);
  // 1e12 s is too long at any step.
  const auto d = trialBudgetExcess(stick(1e-3, 1e12));
  ASSERT_TRUE(d);
  EXPECT_EQ(d->field, BudgetField::Duration);
  // Exactly at the limit is allowed; one step more is not.
  EXPECT_FALSE(trialBudgetExcess(stick(1e-3, kMaxTrialSteps * 1e-3)));
  EXPECT_TRUE(trialBudgetExcess(stick(1e-3, (kMaxTrialSteps + 1) * 1e-3)));
}

TEST(TrialBudget, EachDelayIsBounded) {
  TrialConfig c = stick(1e-3, 1.0);
  c.reaction_delay = 1e300;
  ASSERT_TRUE(trialBudgetExcess(c));
  EXPECT_EQ(trialBudgetExcess(c)->field, BudgetField::ReactionDelay);
  c.reaction_delay = kMaxDelaySeconds;  // the limit itself is allowed
  EXPECT_FALSE(trialBudgetExcess(c));
  c.visual_delay = 61.0;
  EXPECT_EQ(trialBudgetExcess(c)->field, BudgetField::VisualDelay);
  c.visual_delay = 0.0;
  c.actuator.motor_delay = 1e6;
  EXPECT_EQ(trialBudgetExcess(c)->field, BudgetField::MotorDelay);
}

TEST(TrialBudget, TheDelayHistoryIsBoundedThroughDt) {
  // A short trial at a tiny step: few steps, but 0.5 s of history at 1e-8 s is 5e7 states.
  const auto e = trialBudgetExcess(stick(1e-8, 0.01));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->field, BudgetField::Dt);
  EXPECT_NE(e->message.find("delay history"), std::string::npos) << e->message;
  // The history the simulation keeps: delay + 0.5 s, in steps, + 3.
  EXPECT_DOUBLE_EQ(delayHistorySteps(0.08, 1e-3), 80 + 3 + 500);
}

TEST(TrialBudget, TheSimulationRefusesAHugeHistoryInsteadOfAllocatingIt) {
  TrialConfig c = stick(1e-9, 1e-6);  // within the step limit
  const ResolvedTrial r = resolve(c);
  // 5e8 states of 4 doubles would be 16 GB: a SpecError, not std::bad_alloc.
  EXPECT_THROW(Simulation(r.plant, r.spec), SpecError);
  c.dt = 1e-3;
  c.duration = 1.0;  // at least one step (resolve refuses a trial shorter than dt)
  const ResolvedTrial ok = resolve(c);
  EXPECT_NO_THROW(Simulation(ok.plant, ok.spec));
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::sim
