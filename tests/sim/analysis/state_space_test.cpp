// sim/analysis/state_space: the first-order form of each plant and scheme, against the
// characteristic function built independently from the plant's matrices
// (sim/analysis/characteristic.h), and Kalman's controllability test of paper 000 sec. 4.3.

#include "sim/analysis/state_space.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "sim/analysis/characteristic.h"
#include "sim/analysis/eigenvalues.h"
#include "sim/analysis/sampled_map.h"
#include "sim/plant_registry.h"

namespace balance::sim {
namespace {
namespace BALANCE_UNITY_ID {

// For gains set in turn to a few values: det(lambda I - A - B K) of `ss` (plant and scheme
// `a`, under `servo`) is Delta at tau = 0 of the characteristic function with the same servo,
// up to its leading coefficient.
void expectLoopIsTheCharacteristic(const Plant& plant, PlantKind kind, Actuation a,
                                   const StateSpace& ss,
                                   const ServoSpec& servo = ServoSpec{ServoKind::Ideal,
                                                                      kHandServoWn}) {
  const std::vector<double> values{0.7, -0.4, 1.3, 0.25, -0.9, 0.6};
  std::vector<std::pair<std::string, double>> named;
  std::size_t i = 0;
  for (const auto& info : gainTable(plant, a)) {
    if (!info.alias) named.emplace_back(info.name, values[i++ % values.size()]);
  }
  const Gains k = makeGains(plant, a, named);
  const Eigen::RowVectorXd K = feedbackRow(ss, plant, k);
  const Polynomial ours = characteristicPolynomial(ss.A + ss.B * K);
  const auto ch = characteristic(plant, a, servo);
  const Polynomial delta = ch.P0 + ch.delayedPolynomial(k);
  ASSERT_EQ(ours.degree(), delta.degree()) << plantName(kind) << " " << actuationName(kind, a);
  const double lead = delta[delta.degree()];
  for (int j = 0; j <= ours.degree(); ++j) {
    EXPECT_NEAR(ours[j], delta[j] / lead, 1e-8 * (1 + std::abs(delta[j] / lead)))
        << plantName(kind) << " " << actuationName(kind, a) << " lambda^" << j;
  }
}

// Where the analogue loop has a state-space form (no jump: effort, acceleration, or no mass
// coupling to the driven coordinate), det(lambda I - A - B K) is Delta at tau = 0 (E = 1) up
// to a constant.
TEST(StateSpace, ClosedLoopPolynomialIsTheCharacteristicFunction) {
  int checked = 0;
  for (PlantKind kind : allPlants()) {
    const auto plant = makePlant(kind);
    for (Actuation a : supportedActuations(kind)) {
      const StateSpace ss = stateSpace(*plant, a);
      if (ss.jumps()) continue;
      expectLoopIsTheCharacteristic(*plant, kind, a, ss);
      ++checked;
    }
  }
  EXPECT_EQ(
      checked,
      4 + 2 + 2 +
          1);  // ball: all four; cart: torque, acceleration; stick: force, acceleration; wheel
}

// With the hand's servo every angle and velocity scheme has a state-space form (the driven
// coordinate is a state, nothing jumps), the pendulum-cart's too (whose ideal analogue loop is
// neutral or advanced), and it agrees with the characteristic function with the servo, built
// independently from the polynomial matrices.
TEST(StateSpace, HandServoLoopIsTheCharacteristicFunctionWithTheServo) {
  const ServoSpec servo{ServoKind::Hand, 60.0};
  int checked = 0;
  for (PlantKind kind : allPlants()) {
    const auto plant = makePlant(kind);
    for (Actuation a : {Actuation::Position, Actuation::Velocity}) {
      const auto schemes = supportedActuations(kind);
      if (std::find(schemes.begin(), schemes.end(), a) == schemes.end()) continue;
      const StateSpace ss = stateSpace(*plant, a, servo);
      EXPECT_FALSE(ss.jumps());
      EXPECT_EQ(ss.size(), 2 * plant->dof());
      expectLoopIsTheCharacteristic(*plant, kind, a, ss, servo);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 3 * 2);  // ball, cart, stick: angle/position and velocity
}

int pbhRank(const StateSpace& ss, std::complex<double> lambda) {
  const int n = ss.size();
  Eigen::MatrixXcd M(n, n + 1);
  M.leftCols(n) = lambda * Eigen::MatrixXcd::Identity(n, n) - ss.A.cast<std::complex<double>>();
  M.col(n) = ss.B.cast<std::complex<double>>();
  const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(M);
  const auto sv = svd.singularValues();
  int r = 0;
  for (int i = 0; i < sv.size(); ++i) r += sv[i] > 1e-9 * sv[0];
  return r;
}

// Paper 000 sec. 4.3 says model 2.3 (pendulum-cart, see-saw angular acceleration as the mv)
// "fails Kalman's criteria of controllability". It does not: the pair (A, B) of
// (x, psi, phi) with psi'' = eps has rank 6, and the Popov-Belevitch-Hautus test (a second
// method) finds no uncontrollable eigenvalue. The same holds for the paper's own eq. 30.
// What fails is stabilization by PD feedback of x and phi alone (README, "Stability
// analysis"), which is not a controllability question.
TEST(StateSpace, Model23IsControllableContraryToPaper000) {
  const auto plant = makePlant(PlantKind::PendulumCartBeam);
  const StateSpace ss = stateSpace(*plant, Actuation::Acceleration);
  ASSERT_EQ(ss.size(), 6);
  EXPECT_EQ(controllabilityRank(ss), 6);
  const Eigen::VectorXcd ev = eigenvalues(ss.A);
  for (int i = 0; i < ev.size(); ++i) EXPECT_EQ(pbhRank(ss, ev[i]), 6) << ev[i];

  // Eq. 30 as printed: x'''' = a phi'' - g eps, phi'' = b phi - eps, state (x, x', x'', x''',
  // phi, phi'), with a, b of eq. 22.
  const double g = 9.81, m2 = 1.0, m3 = 0.1, l3 = 1.0;
  const double a = 3 * m3 * g / (m3 + 4 * m2), b = 6 * g * (m2 + m3) / (l3 * (m3 + 4 * m2));
  StateSpace eq30;
  eq30.A = Eigen::MatrixXd::Zero(6, 6);
  eq30.A(0, 1) = eq30.A(1, 2) = eq30.A(2, 3) = 1.0;
  eq30.A(3, 4) = a * b;  // a phi'' = a (b phi - eps)
  eq30.A(4, 5) = 1.0;
  eq30.A(5, 4) = b;
  eq30.B = Eigen::VectorXd::Zero(6);
  eq30.B[3] = -(a + g);
  eq30.B[5] = -1.0;
  EXPECT_EQ(controllabilityRank(eq30), 6);
}

// Every scheme of every plant is controllable through its manipulated variable.
TEST(StateSpace, EveryPlantAndSchemeIsControllable) {
  for (PlantKind kind : allPlants()) {
    const auto plant = makePlant(kind);
    for (Actuation a : supportedActuations(kind)) {
      const StateSpace ss = stateSpace(*plant, a);
      EXPECT_EQ(controllabilityRank(ss), ss.size())
          << plantName(kind) << " " << actuationName(kind, a);
    }
  }
}

// The stick's base and the wheel's angle are read by nothing when only the angle is fed back:
// they are dropped (their eigenvalue is 0), as characteristic.h's reduced() divides lambda^k.
TEST(StateSpace, UnobservedIntegratorsAreDropped) {
  const auto stick = makePlant(PlantKind::StickCart);
  StateSpace ss = stateSpace(*stick, Actuation::Effort);
  Gains k;
  k.P[1] = 1.2;
  k.D[1] = 0.1;
  Eigen::RowVectorXd K = feedbackRow(ss, *stick, k);
  EXPECT_EQ(dropUnobserved(ss, K), 2);
  EXPECT_EQ(ss.size(), 2);
  const auto wheel = makePlant(PlantKind::ReactionWheel);
  StateSpace sw = stateSpace(*wheel, Actuation::Effort);
  const Gains kw =
      makeGains(*wheel, Actuation::Effort, {{"pphi", 79.3}, {"dphi", 12.96}, {"dpsi", 0.2}});
  Eigen::RowVectorXd Kw = feedbackRow(sw, *wheel, kw);
  EXPECT_EQ(dropUnobserved(sw, Kw), 1);
  EXPECT_EQ(sw.size(), 3);  // phi, phi_dot, psi_dot: paper 003 eq. 11
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::sim
