// Names accepted everywhere: sim/model_code, sim/plant_registry, sim/actuation, sim/gains.

#include <gtest/gtest.h>

#include "sim/actuation.h"
#include "sim/gains.h"
#include "sim/model_code.h"
#include "sim/plant_registry.h"
#include "sim/spec_error.h"
#include "sim/trial_config.h"

namespace balance::sim {
namespace {
namespace BALANCE_UNITY_ID {

TEST(ModelCode, AllSixteenRoundTrip) {
  int count = 0;
  for (char p : {'1', '2'}) {
    for (char s : {'1', '2', '3', '4'}) {
      for (char c : {'1', '2'}) {
        const std::string code = {p, '.', s, '.', c};
        EXPECT_EQ(formatModelCode(parseModelCode(code)), code);
        ++count;
      }
    }
  }
  EXPECT_EQ(count, 16);
  const ModelCode m = parseModelCode("1.4.2");
  EXPECT_EQ(m.plant, PlantKind::BallBeam);
  EXPECT_EQ(m.actuation, Actuation::Effort);
  EXPECT_TRUE(m.delayed);
  EXPECT_EQ(parseModelCode("2.1.1").actuation, Actuation::Position);
}

TEST(ModelCode, RejectsOthersWithTheAcceptedForm) {
  for (const char* bad : {"", "1.5.2", "3.1.1", "1.4", "1-4-2", "1.4.2 "}) {
    try {
      parseModelCode(bad);
      ADD_FAILURE() << bad;
    } catch (const SpecError& e) {
      EXPECT_NE(std::string(e.what()).find("e.g. 1.4.2"), std::string::npos);
    }
  }
}

TEST(PlantRegistry, NamesAndOverrides) {
  for (PlantKind k : allPlants()) EXPECT_EQ(parsePlantName(plantName(k)), k);
  EXPECT_THROW(parsePlantName("ball"), SpecError);
  const auto p = makePlant(PlantKind::StickCart, {{"l", 0.5}});
  EXPECT_EQ(p->params()[1].value, 0.5);
  try {
    makePlant(PlantKind::StickCart, {{"length", 0.5}});
    ADD_FAILURE();
  } catch (const SpecError& e) {
    EXPECT_NE(std::string(e.what()).find("accepted: m, l, g"), std::string::npos) << e.what();
  }
  EXPECT_THROW(makePlant(PlantKind::BallBeam, {{"m2", -1.0}}), SpecError);
}

TEST(Actuation, SchemesPerPlant) {
  EXPECT_EQ(supportedActuations(PlantKind::BallBeam).size(), 4u);
  EXPECT_EQ(supportedActuations(PlantKind::ReactionWheel).size(), 1u);
  EXPECT_EQ(parseActuation(PlantKind::BallBeam, "angle"), Actuation::Position);
  EXPECT_EQ(parseActuation(PlantKind::StickCart, "force"), Actuation::Effort);
  EXPECT_THROW(parseActuation(PlantKind::StickCart, "torque"), SpecError);
  EXPECT_EQ(manipulatedUnit(PlantKind::BallBeam, Actuation::Velocity), "rad/s");
  EXPECT_EQ(manipulatedUnit(PlantKind::StickCart, Actuation::Effort), "N");
}

std::vector<std::string> primaryGains(PlantKind k, Actuation a) {
  std::vector<std::string> out;
  for (const auto& g : gainTable(*makePlant(k), a)) {
    if (!g.alias) out.push_back(g.name + " [" + g.unit + "]");
  }
  return out;
}

// The papers' gain names and their units.
TEST(Gains, PaperNamesAndUnits) {
  using V = std::vector<std::string>;
  EXPECT_EQ(primaryGains(PlantKind::BallBeam, Actuation::Position),
            (V{"Px [rad/m]", "Dx [rad s/m]"}));  // paper 000 eq. 2
  EXPECT_EQ(primaryGains(PlantKind::BallBeam, Actuation::Effort),
            (V{"Px [N m/m]", "Ppsi [N m/rad]", "Dx [N m s/m]", "Dpsi [N m s/rad]"}));  // eq. 17
  EXPECT_EQ(primaryGains(PlantKind::PendulumCartBeam, Actuation::Velocity),
            (V{"Px [rad/(m s)]", "Pphi [rad/(rad s)]", "Dx [rad/m]", "Dphi [rad/rad]"}));  // eq. 27
  EXPECT_EQ(primaryGains(PlantKind::StickCart, Actuation::Effort),
            (V{"P [N/rad]", "D [N s/rad]", "Px [N/m]", "Dx [N s/m]"}));  // paper 001 eq. 2.2
  EXPECT_EQ(primaryGains(PlantKind::ReactionWheel, Actuation::Effort),
            (V{"Pphi [N m/rad]", "Ppsi [N m/rad]", "Dphi [N m s/rad]", "Dpsi [N m s/rad]"}));
}

TEST(Gains, UnknownOrDuplicateGainsAreErrors) {
  const auto ball = makePlant(PlantKind::BallBeam);
  try {
    makeGains(*ball, Actuation::Position, {{"Ppsi", 1.0}});  // psi is driven under angle control
    ADD_FAILURE();
  } catch (const SpecError& e) {
    EXPECT_NE(std::string(e.what()).find("accepted: Px, Dx"), std::string::npos) << e.what();
  }
  const auto stick = makePlant(PlantKind::StickCart);
  EXPECT_THROW(makeGains(*stick, Actuation::Effort, {{"P", 1.0}, {"Pphi", 1.0}}), SpecError);
  const Gains g = makeGains(*stick, Actuation::Effort, {{"P", 1.5}, {"D", 0.1}});
  EXPECT_EQ(g.P[1], 1.5);
  EXPECT_EQ(g.D[1], 0.1);
  EXPECT_EQ(listGains(*stick, Actuation::Effort, g).front().first, "P");
}

TEST(TrialConfig, KernelNames) {
  EXPECT_EQ(parseKernel("discrete").kind, DelayKernel::Kind::Discrete);
  EXPECT_EQ(parseKernel("gamma:2").n, 2);
  EXPECT_EQ(formatKernel(parseKernel("gamma:12")), "gamma:12");
  for (const char* bad : {"gamma", "gamma:0", "gamma:-1", "gamma:2x", "normal"}) {
    EXPECT_THROW(parseKernel(bad), SpecError) << bad;
  }
}

TEST(TrialConfig, ResolveChecksStateNames) {
  TrialConfig c;
  c.plant = PlantKind::BallBeam;
  c.actuation = Actuation::Effort;
  c.initial = {{"x", 0.1}, {"psi_dot", 0.2}};
  c.gains = {{"Px", 1.0}};
  const ResolvedTrial r = resolve(c);
  EXPECT_EQ(r.spec.initial[0], 0.1);
  EXPECT_EQ(r.spec.initial[3], 0.2);
  c.initial = {{"phi", 0.1}};
  EXPECT_THROW(resolve(c), SpecError);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::sim
