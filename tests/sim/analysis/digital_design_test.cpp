// sim/analysis/digital_design: the best spectral radius under digital control and the
// critical period, against the closed forms Gauss-Lucas gives for the reaction wheel
// (paper 003): rho_min(T) = (2 cosh(alpha T) + 1)/4, T_crit = arccosh(3/2)/alpha (delay = T).

#include "sim/analysis/digital_design.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/plant_registry.h"
#include "sim/reaction_wheel_pendulum.h"

namespace balance::sim {
namespace {
namespace BALANCE_UNITY_ID {

const std::vector<std::string> kWheelGains{"Pphi", "Dphi", "Dpsi"};

TEST(DigitalDesign, ReactionWheelOptimumIsTheMeanOfTheMultipliers) {
  const auto p = makePlant(PlantKind::ReactionWheel);
  const double alpha = std::sqrt(static_cast<const ReactionWheelPendulum&>(*p).alpha2());
  SearchOptions o;
  o.random_starts = 2;
  for (double T : {0.02, 0.04, 0.1}) {
    const DigitalBest b = bestDigital(*p, Actuation::Effort, kWheelGains, Sampling{T, 1}, o);
    const double want = (2 * std::cosh(alpha * T) + 1) / 4;  // trace(G) / 4, G is 4 x 4
    EXPECT_TRUE(b.structured);
    EXPECT_TRUE(b.proven) << "T " << T;
    EXPECT_NEAR(b.bound, want, 1e-12 * want);
    // The computed 4-fold multiplier splits by ~eps^(1/4).
    EXPECT_NEAR(b.radius, want, 1e-3 * want);
  }
}

TEST(DigitalDesign, ReactionWheelCriticalPeriod) {
  const auto p = makePlant(PlantKind::ReactionWheel);
  const double alpha = std::sqrt(static_cast<const ReactionWheelPendulum&>(*p).alpha2());
  SearchOptions o;
  o.random_starts = 2;
  const DigitalCritical c =
      criticalSamplingPeriod(*p, Actuation::Effort, kWheelGains, 1, 1e-3, 1.0, o);
  ASSERT_TRUE(c.found);
  EXPECT_NEAR(c.period_crit, std::acosh(1.5) / alpha, 1e-9);
  EXPECT_TRUE(c.below.proven);
  EXPECT_LT(c.below.radius, 1.0);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::sim
