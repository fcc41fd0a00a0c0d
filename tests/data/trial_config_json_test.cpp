// TrialConfig <-> JSON: an exact round trip of every field, doubles bit for bit.

#include "data/trial_config_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "sim/plant_registry.h"
#include "tests/data/store_fixtures.h"

namespace balance::data {
namespace {
namespace BALANCE_UNITY_ID {

bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

void expectSame(const sim::NamedValues& a, const sim::NamedValues& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].first, b[i].first) << what;
    EXPECT_TRUE(sameBits(a[i].second, b[i].second)) << what << " " << a[i].first;
  }
}

// Every field of sim::TrialConfig (the size check below notices a new one).
void expectSame(const sim::TrialConfig& a, const sim::TrialConfig& b) {
  EXPECT_EQ(a.plant, b.plant);
  expectSame(a.params, b.params, "params");
  EXPECT_EQ(a.actuation, b.actuation);
  EXPECT_TRUE(sameBits(a.dt, b.dt));
  EXPECT_TRUE(sameBits(a.duration, b.duration));
  EXPECT_TRUE(sameBits(a.visual_delay, b.visual_delay));
  EXPECT_EQ(a.visual_interpolation, b.visual_interpolation);
  EXPECT_TRUE(sameBits(a.mapping.gain, b.mapping.gain));
  EXPECT_TRUE(sameBits(a.mapping.dead_zone, b.mapping.dead_zone));
  EXPECT_TRUE(sameBits(a.actuator.saturation, b.actuator.saturation));
  EXPECT_TRUE(sameBits(a.actuator.quantum, b.actuator.quantum));
  EXPECT_TRUE(sameBits(a.actuator.sampling_period, b.actuator.sampling_period));
  EXPECT_TRUE(sameBits(a.actuator.motor_delay, b.actuator.motor_delay));
  EXPECT_EQ(a.actuator.servo.kind, b.actuator.servo.kind);
  EXPECT_TRUE(sameBits(a.actuator.servo.wn, b.actuator.servo.wn));
  EXPECT_EQ(a.model_subject, b.model_subject);
  expectSame(a.gains, b.gains, "gains");
  EXPECT_TRUE(sameBits(a.reaction_delay, b.reaction_delay));
  EXPECT_EQ(a.kernel.kind, b.kernel.kind);
  EXPECT_EQ(a.kernel.n, b.kernel.n);
  expectSame(a.thresholds, b.thresholds, "thresholds");
  EXPECT_TRUE(sameBits(a.motor_noise, b.motor_noise));
  EXPECT_TRUE(sameBits(a.noise_period, b.noise_period));
  EXPECT_EQ(a.noise_interpolation, b.noise_interpolation);
  EXPECT_TRUE(sameBits(a.noise_tau, b.noise_tau));
  EXPECT_TRUE(sameBits(a.output_lag, b.output_lag));
  EXPECT_EQ(a.seed, b.seed);
  expectSame(a.initial, b.initial, "initial");
}

#if defined(__x86_64__) && defined(__GLIBCXX__)
// A field added to sim::TrialConfig changes its size: add it to data/trial_config_json.cpp
// and to expectSame above, then update this number.
static_assert(sizeof(sim::TrialConfig) == 280, "sim::TrialConfig changed: update the JSON");
#endif

// Every field away from its default, with doubles that have no short decimal form.
sim::TrialConfig everythingSet() {
  sim::TrialConfig c;
  c.plant = sim::PlantKind::PendulumCartBeam;
  c.params = {{"m1", 2.0 / 3.0}, {"l3", 0.1 + 0.2}, {"m1", 1e-300}};  // order and repeats kept
  c.actuation = sim::Actuation::Acceleration;
  c.dt = 1.0 / 3000.0;
  c.duration = 12.345678901234567;
  c.visual_delay = std::nextafter(0.04, 1.0);
  c.visual_interpolation = sim::Interpolation::Hold;
  c.mapping.gain = -3.0e7;
  c.mapping.dead_zone = 0.05;
  c.actuator.saturation = 4.9e-324;  // the smallest subnormal
  c.actuator.quantum = 0.001;
  c.actuator.sampling_period = 0.002;
  c.actuator.motor_delay = 0.003;
  c.actuator.servo = {sim::ServoKind::Ideal, 1.0 / 3.0};
  c.model_subject = false;
  c.gains = {{"Px", -0.0}, {"Dphi", std::numeric_limits<double>::max()}};
  c.reaction_delay = 0.25;
  c.kernel = {sim::DelayKernel::Kind::Gamma, 17};
  c.thresholds = {{"phi", 0.002}, {"phi_dot", 1e-9}};
  c.motor_noise = 0.07;
  c.noise_period = 0.02;
  c.noise_interpolation = sim::Interpolation::Hold;
  c.noise_tau = 0.1 + 0.2;
  c.output_lag = 1.0 / 7.0;
  c.seed = std::numeric_limits<std::uint64_t>::max();
  c.initial = {{"x", 0.1}, {"phi_dot", -M_PI}};
  return c;
}

TEST(TrialConfigJson, EveryFieldRoundTripsExactly) {
  const sim::TrialConfig c = everythingSet();
  const std::string json = trialConfigToJson(c);
  expectSame(c, trialConfigFromJson(json));
  // And the text is stable: printing what was read gives the same text.
  EXPECT_EQ(trialConfigToJson(trialConfigFromJson(json)), json);
}

TEST(TrialConfigJson, DefaultsRoundTrip) {
  const sim::TrialConfig c;
  expectSame(c, trialConfigFromJson(trialConfigToJson(c)));
  // Infinite saturation (no limit), which JSON cannot write as a number.
  EXPECT_NE(trialConfigToJson(c).find("\"saturation\":\"inf\""), std::string::npos);
}

// A record written before issue 18 has no servo and no noise_interpolation: it ran the ideal
// schemes and held noise, and must replay so (the defaults are now the hand servo and linear
// noise).
TEST(TrialConfigJson, RecordsWithoutTheServoReadAsIdealAndHeld) {
  const sim::TrialConfig old = trialConfigFromJson(
      R"({"plant":"ball-beam","actuation":"angle","actuator":{"saturation":"inf","quantum":0,)"
      R"("sampling_period":0,"motor_delay":0},"motor_noise":0.01,"noise_period":0.01})");
  EXPECT_EQ(old.actuator.servo.kind, sim::ServoKind::Ideal);
  EXPECT_EQ(old.noise_interpolation, sim::Interpolation::Hold);
  EXPECT_EQ(trialConfigFromJson("{}").actuator.servo.kind, sim::ServoKind::Ideal);
  const sim::TrialConfig now;
  EXPECT_EQ(now.actuator.servo.kind, sim::ServoKind::Hand);
  EXPECT_EQ(now.noise_interpolation, sim::Interpolation::Linear);
  EXPECT_EQ(trialConfigFromJson(trialConfigToJson(now)).actuator.servo.kind, sim::ServoKind::Hand);
  EXPECT_THROW(trialConfigFromJson(R"({"actuator":{"servo":"fast"}})"), ConfigJsonError);
}

TEST(TrialConfigJson, EveryPlantAndSchemeRoundTrips) {
  for (sim::PlantKind p : sim::allPlants()) {
    for (sim::Actuation a : sim::supportedActuations(p)) {
      sim::TrialConfig c;
      c.plant = p;
      c.actuation = a;
      const sim::TrialConfig back = trialConfigFromJson(trialConfigToJson(c));
      EXPECT_EQ(back.plant, p);
      EXPECT_EQ(back.actuation, a);
    }
  }
}

TEST(TrialConfigJson, MissingKeysTakeTheDefaultsButForTheServoAndNoise) {
  const sim::TrialConfig c = trialConfigFromJson("{\"plant\": \"stick-cart\", \"duration\": 5}");
  sim::TrialConfig want;
  want.plant = sim::PlantKind::StickCart;
  want.duration = 5;
  // But for the two keys added by issue 18: absent, they mean what records ran before them.
  want.actuator.servo.kind = sim::ServoKind::Ideal;
  want.noise_interpolation = sim::Interpolation::Hold;
  expectSame(want, c);
}

std::string errorOf(const std::string& json) {
  return testing::errorText<ConfigJsonError>([&] { trialConfigFromJson(json); }, "<accepted>");
}

TEST(TrialConfigJson, BadInputIsNamed) {
  EXPECT_NE(errorOf("{\"duraton\": 5}").find("unknown key 'duraton'"), std::string::npos);
  EXPECT_NE(errorOf("{\"mapping\": {\"gian\": 2}}").find("unknown key 'gian' in mapping"),
            std::string::npos);
  EXPECT_NE(errorOf("{\"plant\": \"boat\"}").find("unknown plant 'boat'"), std::string::npos);
  EXPECT_NE(errorOf("{\"plant\": \"ball-beam\", \"actuation\": \"force\"}").find("'actuation'"),
            std::string::npos);
  EXPECT_NE(errorOf("{\"seed\": -1}").find("'seed'"), std::string::npos);
  EXPECT_NE(errorOf("{\"dt\": \"fast\"}").find("'dt' must be a number"), std::string::npos);
  EXPECT_NE(errorOf("{\"gains\": {\"Px\": 1}}").find("[name, value] pairs"), std::string::npos);
  EXPECT_NE(errorOf("[1, 2").find("not valid JSON"), std::string::npos);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::data
