// Subject identification (sim/analysis/identify.h) on synthetic trials whose truth is known
// (tests/sim/analysis/identify_cases.h): the validation table's goals on a few seeds, the
// bias of plain least squares that the method exists to remove, every quality verdict, and
// the bootstrap's independence of the thread count. The goals (issue 12): |tau_s error|
// <= 10 ms at 60 s and <= 20 ms at 30 s, relative gain errors <= 2 % (position gains) and
// <= 5 % (derivative gains); pd-lag recovers tau_s within 15 ms under a 50 ms output lag.

#include "sim/analysis/identify.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/rng.h"
#include "sim/spec_error.h"
#include "tests/sim/analysis/identify_cases.h"

namespace balance::sim {
namespace {
namespace BALANCE_UNITY_ID {

using testing::IdentifyCase;

// The case's goals on one trial; returns the fit.
IdentifyResult expectGoals(const IdentifyCase& k, std::uint64_t seed, double tau_tol) {
  const TrialSamples t = testing::caseTrial(k, seed);
  IdentifyOptions o = k.options;
  o.bootstrap = 0;
  const IdentifyResult r = identify(t, o);
  EXPECT_EQ(r.quality, IdentifyQuality::Ok) << k.name << ": " << r.reason;
  EXPECT_NEAR(r.tau_s, k.tau, tau_tol) << k.name << " seed " << seed;
  EXPECT_NEAR(r.tau_total, r.tau_s + k.truth.visual_delay, 1e-12);
  for (const auto& [name, truth] : k.gains) {
    const GainEstimate* g = testing::fittedGain(r, name);
    if (g == nullptr) {
      ADD_FAILURE() << "no gain " << name;
      continue;
    }
    // Within 4 asymptotic standard errors (the likelihood's own precision, sigma_w^2 (X'X)^-1):
    // a consistent estimator misses that on fewer than 1 in 10^4 trials.
    EXPECT_GT(g->se, 0.0);
    EXPECT_NEAR(g->value, truth, 4 * g->se) << k.name << " " << name << " seed " << seed;
    // The goal itself wherever the trial holds the information for it (2 se within half the
    // goal); how often it is met over hundreds of trials is the validation table's.
    const double goal = g->order == 0 ? 0.02 : 0.05;
    if (2 * g->se <= 0.5 * goal * std::abs(truth)) {
      EXPECT_NEAR(g->value / truth, 1.0, goal) << k.name << " " << name << " seed " << seed;
    }
  }
  return r;
}

TEST(Identify, StickAt60sMeetsTheGoals) {
  for (std::uint64_t seed : {1}) {
    const IdentifyResult r = expectGoals(testing::stickCase(60), seed, 0.010);
    EXPECT_GT(r.holdout_vaf, 0.3);
    EXPECT_GE(r.noise.order(), 1);  // coloured noise is found coloured
    EXPECT_LE(r.tau_profile.lo, r.tau_s);
    EXPECT_GE(r.tau_profile.hi, r.tau_s);
  }
}

TEST(Identify, StickAt30sMeetsTheGoals) {
  expectGoals(testing::stickCase(30), 3, 0.020);
}

TEST(Identify, Model142FourGainsMeetTheGoalsAt30s) {
  expectGoals(testing::model142Case(30), 4, 0.020);
}

TEST(Identify, ReactionWheelMeetsTheGoalsUnderPaper003Names) {
  const IdentifyResult r = expectGoals(testing::wheelCase(30), 5, 0.020);
  // The scaled names are the primary ones here; the physical Pphi, Dphi, Dpsi are aliases.
  bool found = false;
  for (const auto& a : r.aliases) {
    if (a.name == "Pphi") {
      found = true;
      EXPECT_NEAR(a.value * a.scale,
                  testing::fitted(r, "pphi") * testing::fittedGain(r, "pphi")->scale, 1e-9);
    }
  }
  EXPECT_TRUE(found);
}

TEST(Identify, PdLagRecoversTheDelayUnderA50msOutputLagAt30s) {
  const IdentifyCase k = testing::lagCase(30, ControllerForm::PDLag);
  const TrialSamples t = testing::caseTrial(k, 6);
  IdentifyOptions o = k.options;
  o.bootstrap = 0;
  const IdentifyResult lag = identify(t, o);
  ASSERT_EQ(lag.quality, IdentifyQuality::Ok) << lag.reason;
  EXPECT_NEAR(lag.tau_s, k.tau, 0.015);
  // The lag is identified more weakly than the delay at 30 s: over seeds 1-8 its estimate
  // ranged 0.025-0.056 s (sd 0.012 s; this seed gives 0.025 s, tau 0.031 s), so the bound is
  // 2.5 sd: the lag is found, not the pure delay (lag 0) nor a lag that would be all of tau.
  EXPECT_NEAR(lag.lag, 0.05, 0.03);
  o.model.form = ControllerForm::PD;
  const IdentifyResult pd = identify(t, o);
  // Without the lag in the model, it is taken for delay: pd's estimate is later, and it fits
  // worse by the information criterion.
  EXPECT_GT(pd.tau_s, lag.tau_s + 0.01);
  EXPECT_GT(pd.bic, lag.bic);
}

TEST(Identify, GammaKernelRecoversItsModeAt30s) {
  expectGoals(testing::gammaCase(30), 7, 0.020);
}

// The reason for the method: with coloured noise, plain least squares on the delayed state
// (ar_max = 0: no noise model) is biased in closed loop (Forssell & Ljung 1999); the
// prediction-error fit with the AR noise model is not.
TEST(Identify, PlainLeastSquaresIsBiasedUnderColouredNoiseAndTheNoiseModelRemovesIt) {
  const IdentifyCase k = testing::stickCase(30);
  const TrialSamples t = testing::caseTrial(k, 8);
  IdentifyOptions o = k.options;
  o.bootstrap = 0;
  const IdentifyResult full = identify(t, o);
  o.ar_max = 0;
  const IdentifyResult plain = identify(t, o);
  const double full_err =
      std::abs(full.tau_s - k.tau) + std::abs(testing::fitted(full, "D") / 0.22 - 1);
  const double plain_err =
      std::abs(plain.tau_s - k.tau) + std::abs(testing::fitted(plain, "D") / 0.22 - 1);
  EXPECT_GT(plain_err, 3 * full_err)
      << "plain tau " << plain.tau_s << " D " << testing::fitted(plain, "D");
}

TEST(Identify, BootstrapIntervalsAreDeterministicForAnyThreadCount) {
  const IdentifyCase k = testing::stickCase(20);
  const TrialSamples t = testing::caseTrial(k, 9);
  IdentifyOptions o = k.options;
  o.bootstrap = 12;
  o.threads = 1;
  const IdentifyResult one = identify(t, o);
  o.threads = 2;
  const IdentifyResult two = identify(t, o);
  ASSERT_EQ(one.quality, IdentifyQuality::Ok) << one.reason;
  EXPECT_EQ(one.replicates + one.replicates_failed, 12);
  EXPECT_EQ(one.tau_ci.lo, two.tau_ci.lo);
  EXPECT_EQ(one.tau_ci.hi, two.tau_ci.hi);
  for (std::size_t j = 0; j < one.gains.size(); ++j) {
    EXPECT_EQ(one.gains[j].ci.lo, two.gains[j].ci.lo);
    EXPECT_EQ(one.gains[j].ci.hi, two.gains[j].ci.hi);
    EXPECT_LT(one.gains[j].ci.lo, one.gains[j].value);
    EXPECT_GT(one.gains[j].ci.hi, one.gains[j].value);
  }
  EXPECT_LT(one.tau_ci.lo, one.tau_s);
  EXPECT_GT(one.tau_ci.hi, one.tau_s);
  o.seed = 2;
  EXPECT_NE(identify(t, o).tau_ci.lo, one.tau_ci.lo);  // another seed, other replicates
}

// A device trial's replicates go through the device's path (u = law / gain clamped, the dead
// zone, the gain): with gain 1, no dead zone and |u| < 1 that path is the identity, so the
// intervals equal the model trial's bit for bit; a dead zone changes the replicates' loop.
TEST(Identify, ADeviceTrialsBootstrapDrivesTheDevicesInputPath) {
  const IdentifyCase k = testing::stickCase(12);
  TrialSamples t = testing::caseTrial(k, 9);
  ASSERT_EQ(t.spec.mapping.gain, 1.0);
  IdentifyOptions o = k.options;
  o.bootstrap = 10;  // the fewest that give an interval
  const IdentifyResult model = identify(t, o);
  t.device_input = true;
  const IdentifyResult device = identify(t, o);
  ASSERT_EQ(device.quality, IdentifyQuality::Ok) << device.reason;
  EXPECT_EQ(device.tau_s, model.tau_s);
  EXPECT_EQ(device.tau_ci.lo, model.tau_ci.lo);
  EXPECT_EQ(device.tau_ci.hi, model.tau_ci.hi);
  t.spec.mapping.dead_zone = 0.02;  // of the input range: a fifth of the law's typical |u|
  const IdentifyResult zoned = identify(t, o);
  EXPECT_EQ(zoned.tau_s, model.tau_s);  // the fit itself does not see the dead zone
  EXPECT_TRUE(zoned.tau_ci.lo != model.tau_ci.lo || zoned.tau_ci.hi != model.tau_ci.hi ||
              zoned.replicates != model.replicates);
}

TEST(Identify, SaysWhyATrialCannotBeIdentified) {
  const IdentifyCase k = testing::stickCase(20);
  IdentifyOptions o = k.options;
  o.bootstrap = 0;
  // Too short.
  TrialConfig c = k.truth;
  c.duration = 4.0;
  IdentifyResult r = identify(recordModelTrial(resolve(c), c.duration), o);
  EXPECT_EQ(r.quality, IdentifyQuality::TooShort);
  EXPECT_NE(r.reason.find("4.00 s of samples"), std::string::npos) << r.reason;
  EXPECT_TRUE(std::isnan(r.tau_s));
  // A fall within the first seconds: gains too weak to hold the stick.
  c = k.truth;
  c.gains = {{"P", 0.5}, {"D", 0.1}};
  c.initial = {{"phi", 0.05}};
  r = identify(recordModelTrial(resolve(c), c.duration), o);
  EXPECT_EQ(r.quality, IdentifyQuality::FellEarly) << r.reason;
  EXPECT_TRUE(r.gains.empty());
  // No excitation: no noise, at rest, so nothing moves and the subject does nothing.
  c = k.truth;
  c.motor_noise = 0.0;
  r = identify(recordModelTrial(resolve(c), c.duration), o);
  EXPECT_EQ(r.quality, IdentifyQuality::NoExcitation) << r.reason;
  // The input unrelated to what was seen: nothing better than a constant.
  TrialSamples t = testing::caseTrial(k, 10);
  Rng rng(3);
  for (long i = 0; i < t.steps(); ++i) t.mv_cmd[i] = rng.normal();
  r = identify(t, o);
  EXPECT_EQ(r.quality, IdentifyQuality::WorseThanConstant)
      << r.reason << " (held-out VAF " << r.holdout_vaf << ")";
  EXPECT_TRUE(r.gains.empty());
  EXPECT_TRUE(std::isnan(r.tau_s));
  EXPECT_FALSE(r.reason.empty());
}

TEST(Identify, NamesAndOptionsAreChecked) {
  EXPECT_EQ(formatControllerModel(parseControllerModel("gamma:3")), "gamma:3");
  EXPECT_EQ(parseControllerModel("pd-lag").form, ControllerForm::PDLag);
  EXPECT_EQ(parseControllerModel("pda").form, ControllerForm::PDA);
  EXPECT_THROW(parseControllerModel("pid"), SpecError);
  EXPECT_THROW(parseControllerModel("gamma:0"), SpecError);
  const IdentifyCase k = testing::stickCase(10);
  const TrialSamples t = testing::caseTrial(k, 1);
  IdentifyOptions o;
  o.bootstrap = 0;
  o.gains = {"Ppsi"};
  EXPECT_THROW(identify(t, o), SpecError);  // the stick has no psi
  o.gains = {"P", "Pphi"};
  EXPECT_THROW(identify(t, o), SpecError);  // one gain under two names
  o.gains = {};
  o.tau_max = -1;
  EXPECT_THROW(identify(t, o), SpecError);
}

TEST(Identify, PdaFindsNoAccelerationGainWhereThereIsNone) {
  IdentifyCase k = testing::stickCase(30);
  k.options.model.form = ControllerForm::PDA;
  const IdentifyResult r = expectGoals(k, 11, 0.020);
  const GainEstimate* a = testing::fittedGain(r, "A");
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->unit, "(N/rad) s^2");
  // |A| small against D times the loop's time scale (0.1 s): no acceleration feedback.
  EXPECT_LT(std::abs(a->value), 0.05 * 0.22 * 0.1);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::sim
