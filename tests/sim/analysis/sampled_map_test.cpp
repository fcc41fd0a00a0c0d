// sim/analysis/sampled_map: the digital control map, against paper 003 eq. 18's closed form
// and against the simulator stepping the plant at 1 kHz with the zero-order hold.

#include "sim/analysis/sampled_map.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "sim/plant_registry.h"
#include "sim/reaction_wheel_pendulum.h"
#include "sim/simulation.h"

namespace balance::sim {
namespace {
namespace BALANCE_UNITY_ID {

struct Wheel {
  std::shared_ptr<const Plant> plant = makePlant(PlantKind::ReactionWheel);
  const ReactionWheelPendulum& rw = static_cast<const ReactionWheelPendulum&>(*plant);
  Gains gains(double pphi, double dphi, double dpsi) const {
    return makeGains(*plant, Actuation::Effort, {{"pphi", pphi}, {"dphi", dphi}, {"dpsi", dpsi}});
  }
};

// Paper 003 eq. 18, typed in: G for x = (phi, phi_dot, psi_dot) and u_{i-1}, with the scaled
// gains of eq. 6-7 and T = tau.
Eigen::Matrix4d paperG(double alpha, double k, double T, double pphi, double dphi, double dpsi) {
  const double ch = std::cosh(alpha * T), sh = std::sinh(alpha * T);
  Eigen::Matrix4d G;
  G << ch, sh / alpha, 0, (ch - 1) / (alpha * alpha),  //
      alpha * sh, ch, 0, sh / alpha,                   //
      0, 0, 1, -k * T,                                 //
      -pphi, -dphi, -dpsi, 0;
  return G;
}

TEST(SampledMap, ReactionWheelIsEquation18) {
  const Wheel w;
  const double alpha = std::sqrt(w.rw.alpha2()), k = w.rw.k(), inertia = w.rw.bodyInertia();
  for (const auto& [T, pp, dp, ds] :
       {std::tuple{0.04, 79.3, 12.96, 0.2}, std::tuple{0.02, 60.0, 8.0, 0.5},
        std::tuple{0.06, 120.0, 20.0, 0.05}}) {
    StateSpace ss = stateSpace(*w.plant, Actuation::Effort);
    Eigen::RowVectorXd K = feedbackRow(ss, *w.plant, w.gains(pp, dp, ds));
    ASSERT_EQ(dropUnobserved(ss, K), 1);
    const SampledMap m = sampledMap(ss, K, T, 1);
    ASSERT_EQ(m.G.rows(), 4);
    const Eigen::Matrix4d P = paperG(alpha, k, T, pp, dp, ds);
    // Ours carries v = Q (N m), the paper's u = -Q / (l^2 m_d + J_A): G = S P S^-1 with
    // S = diag(1, 1, 1, -inertia).
    Eigen::Matrix4d S = Eigen::Matrix4d::Identity();
    S(3, 3) = -inertia;
    const Eigen::Matrix4d want = S * P * S.inverse();
    EXPECT_LT((m.G - want).cwiseAbs().maxCoeff(), 1e-12 * want.cwiseAbs().maxCoeff()) << "T " << T;
    const Multipliers a = multipliers(m.G), b = multipliers(P);
    EXPECT_NEAR(a.radius, b.radius, 1e-12);
  }
}

// Paper 003 sec. 3: the experimental gains (tau = T = 0.04 s, p_phi = 79.3, d_phi = 12.96,
// d_psi = 0.2) are stable under digital control.
TEST(SampledMap, ExperimentalPointIsStable) {
  const Wheel w;
  StateSpace ss = stateSpace(*w.plant, Actuation::Effort);
  Eigen::RowVectorXd K = feedbackRow(ss, *w.plant, w.gains(79.3, 12.96, 0.2));
  dropUnobserved(ss, K);
  const Multipliers m = multipliers(sampledMap(ss, K, 0.04, 1).G);
  ::testing::Test::RecordProperty("spectral_radius", std::to_string(m.radius));
  EXPECT_LT(m.radius, 1.0);
  EXPECT_GT(m.radius, 0.5);
}

// The model subject with gains `gains` sampling every T and reading the state one period
// back (delay = T, paper 003's digital case), from `initial`.
SimulationSpec sampledSubject(Actuation a, const Gains& gains, double T, const State& initial) {
  SimulationSpec spec;
  spec.actuation = a;
  spec.actuator.sampling_period = T;
  SubjectModelSpec model;
  model.gains = gains;
  model.reaction_delay = T;
  spec.model = model;
  spec.initial = initial;
  return spec;
}

// The map against the simulator (RK4 at 1 kHz, zero-order hold every 40 steps, the model
// subject reading the state one period back), at an amplitude where sin phi = phi to 1e-12.
TEST(SampledMap, MatchesTheSimulatorAtTheSamplingInstants) {
  const Wheel w;
  const double T = 0.04;
  const Gains gains = w.gains(79.3, 12.96, 0.2);
  State initial = State::Zero(4);
  initial[0] = 1e-6;
  const SimulationSpec spec = sampledSubject(Actuation::Effort, gains, T, initial);
  Simulation sim(w.plant, spec);

  const StateSpace ss = stateSpace(*w.plant, Actuation::Effort);  // full: the wheel angle too
  const Eigen::RowVectorXd K = feedbackRow(ss, *w.plant, gains);
  const SampledMap m = sampledMap(ss, K, T, 1);
  Eigen::VectorXd z(5);
  z << 1e-6, 0, 0, 0, K.dot(Eigen::VectorXd(spec.initial));  // history before t = 0 = x_0
  double worst = 0.0;
  for (int i = 0; i < 100; ++i) {
    for (int s = 0; s < 40; ++s) sim.stepModel();
    z = m.G * z;
    const State x = sim.state();
    for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(x[c] - z[c]) / 1e-6);
  }
  EXPECT_LT(worst, 1e-6);
}

// A kinematic scheme whose held input's jumps move the state (pendulum-cart, see-saw angular
// velocity as the mv, the ideal scheme): the map's J term against the simulator's impulsive
// velocity update.
TEST(SampledMap, VelocitySchemeJumpsMatchTheSimulator) {
  const auto plant = makePlant(PlantKind::PendulumCartBeam);
  const Actuation a = Actuation::Velocity;
  const Gains gains =
      makeGains(*plant, a, {{"Px", 0.3}, {"Dx", 0.5}, {"Pphi", 1.5}, {"Dphi", 0.2}});
  const double T = 0.02;
  State initial = State::Zero(6);
  initial[2] = 1e-6;
  SimulationSpec spec = sampledSubject(a, gains, T, initial);
  spec.actuator.servo.kind = ServoKind::Ideal;  // the papers' scheme: the rate jumps
  Simulation sim(plant, spec);

  const StateSpace ss = stateSpace(*plant, a);
  ASSERT_TRUE(ss.jumps());
  const Eigen::RowVectorXd K = feedbackRow(ss, *plant, gains);
  const SampledMap m = sampledMap(ss, K, T, 1);
  ASSERT_TRUE(m.tracks_previous);
  const int n = ss.size();
  Eigen::VectorXd x0(n);
  for (int j = 0; j < n; ++j) x0[j] = spec.initial[ss.plant_state[j]];
  Eigen::VectorXd z(n + 2);
  z << x0, K.dot(x0), 0.0;  // v_0 from the constant history; v_{-1} = the initial psi_dot
  double worst = 0.0;
  for (int i = 0; i < 25; ++i) {
    for (int s = 0; s < 20; ++s) sim.stepModel();
    z = m.G * z;
    const State x = sim.state();
    const State mine = plantStateOf(ss, *plant, z.head(n), z[n + 1]);
    for (int c = 0; c < 6; ++c) worst = std::max(worst, std::abs(x[c] - mine[c]) / 1e-6);
  }
  EXPECT_LT(worst, 1e-5);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::sim
