// Issue 18: under the kinematic schemes the see-saw must follow the subject's hand, not the
// device's report times. The same smooth command, u = 0.5 sin(2 pi t), reaches the simulation
// as a script sampled every 1, 4 and 8 ms (protocols/script_input.h holds each sample until the
// next), the way a joystick reporting at 1000, 250 and 125 Hz delivers a hand's motion.
//
// The bound: sampling every T holds each value for T, a mean latency of T / 2 (at most 4 ms
// here), which shifts a trajectory by that much time and changes nothing else. So the largest
// |psi'| (the quantity that flings the ball: x psi'^2) agrees within 10 % and the time the
// plant survives within 5 % between the report intervals.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "sim/plant_registry.h"
#include "sim/simulation.h"

namespace balance::sim {
namespace {
namespace BALANCE_UNITY_ID {

struct Outcome {
  double max_psi_dot = 0.0;  // rad/s, largest |psi'| while the plant has not failed
  double survival = 0.0;     // s, the failure time, or the trial's length
};

struct Command {
  PlantKind plant;
  Actuation actuation;
  double gain;      // mv per unit u
  State initial;    // plant state at t = 0
  double duration;  // s
};

constexpr double kDt = 1e-3;

// u = 0.5 sin(2 pi t) sampled every `report` s and held: the value at step k is the sample
// of the latest report time t_i = floor(t_k / report) report (the script's hold rule).
Outcome run(const Command& c, double report, const ActuatorSpec& actuator) {
  SimulationSpec spec;
  spec.actuation = c.actuation;
  spec.dt = kDt;
  spec.mapping.gain = c.gain;
  spec.mapping.dead_zone = 0.02;  // quickstart.toml's
  spec.actuator = actuator;
  spec.initial = c.initial;
  const auto plant = makePlant(c.plant, {});
  Simulation s(plant, spec);
  const int psi_dot = plant->stateIndex("psi_dot");
  const long per_report = std::lround(report / kDt);
  const long steps = std::lround(c.duration / kDt);
  Outcome o;
  o.survival = c.duration;
  for (long k = 0; k < steps && s.failure() == nullptr; ++k) {
    const double t_report = static_cast<double>((k / per_report) * per_report) * kDt;
    s.step(0.5 * std::sin(2.0 * std::numbers::pi * t_report));
    if (s.failure() == nullptr) {
      o.max_psi_dot = std::max(o.max_psi_dot, std::abs(s.state()[psi_dot]));
    }
  }
  if (s.failure() != nullptr) o.survival = s.failureTime();
  return o;
}

State ballAt(double x) {
  State s = State::Zero(4);
  s[0] = x;
  return s;
}

// quickstart.toml: the ball on the see-saw, angle control, input gain 0.3 rad, the ball
// starting 0.15 m off centre (the protocol's jitter left out).
const Command kQuickstart{PlantKind::BallBeam, Actuation::Position, 0.3, ballAt(0.15), 15.0};

void expectReportRateIndependent(const Command& c, const ActuatorSpec& actuator) {
  const Outcome ref = run(c, 1e-3, actuator);
  std::printf("%s, %s: report 1 ms: max |psi'| %.4g rad/s, survives %.4g s\n",
              std::string(plantName(c.plant)).c_str(),
              std::string(actuationName(c.plant, c.actuation)).c_str(), ref.max_psi_dot,
              ref.survival);
  for (double report : {4e-3, 8e-3}) {
    const Outcome o = run(c, report, actuator);
    std::printf("  report %g ms: max |psi'| %.4g rad/s, survives %.4g s\n", report * 1e3,
                o.max_psi_dot, o.survival);
    EXPECT_NEAR(o.max_psi_dot, ref.max_psi_dot, 0.10 * ref.max_psi_dot)
        << "report every " << report * 1e3 << " ms: max |psi'| " << o.max_psi_dot << " vs "
        << ref.max_psi_dot << " rad/s at 1 ms";
    EXPECT_NEAR(o.survival, ref.survival, 0.05 * ref.survival)
        << "report every " << report * 1e3 << " ms: survives " << o.survival << " s vs "
        << ref.survival << " s at 1 ms";
  }
}

State pendulumCartAt(double x) {
  State s = State::Zero(6);
  s[0] = x;
  return s;
}

// The default actuator: the hand's servo (sim/servo.h) under angle and velocity control.
TEST(ReportRate, QuickstartBallUnderAngleControl) {
  expectReportRateIndependent(kQuickstart, ActuatorSpec{});
}

TEST(ReportRate, BallUnderVelocityControl) {
  expectReportRateIndependent({PlantKind::BallBeam, Actuation::Velocity, 1.0, ballAt(0.15), 15.0},
                              ActuatorSpec{});
}

TEST(ReportRate, PendulumCartUnderAngleControl) {
  expectReportRateIndependent(
      {PlantKind::PendulumCartBeam, Actuation::Position, 0.3, pendulumCartAt(0.15), 15.0},
      ActuatorSpec{});
}

TEST(ReportRate, PendulumCartUnderVelocityControl) {
  expectReportRateIndependent(
      {PlantKind::PendulumCartBeam, Actuation::Velocity, 1.0, pendulumCartAt(0.15), 15.0},
      ActuatorSpec{});
}

// The second finding: quickstart's model subject (delay 0.1 s) with motor noise of
// 0.005 rad. Held noise under the ideal angle scheme jumps the see-saw by up to ~0.02 rad in
// 1 ms every 10 ms and the ball leaves the beam within 1.1-1.3 s (seeds 1-3); with the hand
// servo and the linearly interpolated noise (the defaults) it balances for 20 s, max |psi'|
// below 1 rad/s.
double noisyQuickstart(ServoKind servo, Interpolation noise, double& max_psi_dot) {
  SimulationSpec spec;
  spec.actuation = Actuation::Position;
  spec.actuator.servo.kind = servo;
  spec.mapping.gain = 0.3;
  spec.initial = ballAt(0.15);
  SubjectModelSpec m;
  m.gains.P[0] = 0.0896164;  // Px, Dx of quickstart.toml
  m.gains.D[0] = 0.156697;
  m.reaction_delay = 0.1;
  m.motor_noise = 0.005;
  m.noise_interpolation = noise;
  m.seed = 1;
  spec.model = m;
  Simulation s(makePlant(PlantKind::BallBeam, {}), spec);
  max_psi_dot = 0.0;
  while (s.time() < 20.0 && s.failure() == nullptr) {
    s.stepModel();
    if (s.time() > 0.1) max_psi_dot = std::max(max_psi_dot, std::abs(s.state()[3]));
  }
  return s.failure() != nullptr ? s.failureTime() : s.time();
}

TEST(ReportRate, ModelSubjectMotorNoiseNoLongerFlingsTheBall) {
  double held_rate = 0.0, smooth_rate = 0.0;
  EXPECT_LT(noisyQuickstart(ServoKind::Ideal, Interpolation::Hold, held_rate), 2.0);
  EXPECT_GE(noisyQuickstart(ServoKind::Hand, Interpolation::Linear, smooth_rate), 20.0 - 1e-9);
  EXPECT_LT(smooth_rate, 1.0);
  EXPECT_GT(held_rate, 10.0);
}

// The papers' ideal angle scheme is kept (actuator.servo = "ideal") and still shows the
// artefact the servo removes: at 8 ms reports each report's step becomes a 1 ms burst.
TEST(ReportRate, IdealAngleSchemeFollowsTheReports) {
  ActuatorSpec ideal;
  ideal.servo.kind = ServoKind::Ideal;
  const Outcome at1 = run(kQuickstart, 1e-3, ideal);
  const Outcome at8 = run(kQuickstart, 8e-3, ideal);
  // A step of the sine's largest slope over 8 ms, carried out in 1 ms: about 8 times psi'.
  EXPECT_GT(at8.max_psi_dot, 5.0 * at1.max_psi_dot);
  EXPECT_LT(at8.survival, 0.8 * at1.survival);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::sim
