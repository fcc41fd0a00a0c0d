// sim/analysis/characteristic: the characteristic function built from each plant's
// linearization, against the papers' printed forms (the test oracles). Both sides are
// evaluated at arbitrary complex lambda with arbitrary gains; they must agree up to one
// constant factor (a characteristic function is defined up to a nonzero constant).

#include "sim/analysis/characteristic.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>

#include "sim/plant_registry.h"
#include "sim/reaction_wheel_pendulum.h"
#include "tests/sim/stick_gamma_polynomial.h"

namespace balance::sim {
namespace {
namespace BALANCE_UNITY_ID {

using C = std::complex<double>;
constexpr double g = 9.81;
const double tau = 0.08;

C E(C lambda) {
  return std::exp(-lambda * tau);
}

// ours(lambda) / paper(lambda) is the same constant at every test point.
void expectProportional(const Characteristic& ch, const Gains& gains,
                        const std::function<C(C)>& paper, C expected_ratio) {
  const C points[] = {{0.3, 1.7}, {-2.1, 0.4}, {1.2, -3.3}, {-0.5, 8.0}, {4.0, 0.1}};
  for (C lam : points) {
    const C ratio = ch(lam, gains, E(lam)) / paper(lam);
    EXPECT_NEAR(std::abs(ratio - expected_ratio), 0.0, 1e-10 * std::abs(expected_ratio))
        << "at lambda = " << lam << ": ratio " << ratio;
  }
}

Gains gainsOf(const Plant& p, Actuation a, const std::vector<std::pair<std::string, double>>& v) {
  return makeGains(p, a, v);
}

// The ball on the see-saw under kinematic scheme `a` (paper 000 model 1.S.2): lambda^n +
// g E (Dx lambda + Px), times m2 = 1 kg, with n the order of P0.
void expectBallEquation(Actuation a, int n) {
  const auto p = makePlant(PlantKind::BallBeam);
  const double Px = 0.7, Dx = 0.3;
  const auto ch = characteristic(*p, a);
  EXPECT_EQ(ch.P0.degree(), n);
  expectProportional(
      ch, gainsOf(*p, a, {{"Px", Px}, {"Dx", Dx}}),
      [&](C l) { return std::pow(l, n) + g * E(l) * (Dx * l + Px); }, 1.0);
}

// Paper 000 eq. 3 (model 1.1.2): lambda^2 + g E (Dx lambda + Px), times m2.
TEST(Characteristic, Model112IsEquation3) {
  expectBallEquation(Actuation::Position, 2);
}

// Model 1.2.2: paper eq. 8 prints a second-order equation, but differentiating eq. 1 with
// omega = psi-dot gives x''' = -g omega: the characteristic function is lambda^3 + g E (Dx
// lambda + Px) (its Fig. 4 caption's "all three characteristic roots" confirms the order).
TEST(Characteristic, Model122IsThirdOrderNotEquation8AsPrinted) {
  expectBallEquation(Actuation::Velocity, 3);
}

// Paper 000 eq. 13 (model 1.3.2): lambda^4 + g E (Dx lambda + Px).
TEST(Characteristic, Model132IsEquation13) {
  expectBallEquation(Actuation::Acceleration, 4);
}

// With the hand's servo (sim/servo.h) the see-saw obeys psi'' = wn^2 (mv - psi) - 2 wn psi'
// under angle control: psi = wn^2 / (lambda + wn)^2 mv, and with x'' = -g psi the loop is
// lambda^2 (lambda + wn)^2 + wn^2 g E (Dx lambda + Px). Under velocity control psi'' =
// wn (mv - psi'): lambda^3 (lambda + wn) + wn g E (Dx lambda + Px). Both tend to the ideal
// schemes' lambda^2 and lambda^3 forms above as wn grows.
TEST(Characteristic, BallWithTheHandServo) {
  const auto p = makePlant(PlantKind::BallBeam);
  const double Px = 0.7, Dx = 0.3, wn = 37.0;
  const ServoSpec servo{ServoKind::Hand, wn};
  const auto angle = characteristic(*p, Actuation::Position, servo);
  EXPECT_EQ(angle.P0.degree(), 4);
  expectProportional(
      angle, gainsOf(*p, Actuation::Position, {{"Px", Px}, {"Dx", Dx}}),
      [&](C l) { return l * l * (l + wn) * (l + wn) + wn * wn * g * E(l) * (Dx * l + Px); }, 1.0);
  const auto velocity = characteristic(*p, Actuation::Velocity, servo);
  EXPECT_EQ(velocity.P0.degree(), 4);
  expectProportional(
      velocity, gainsOf(*p, Actuation::Velocity, {{"Px", Px}, {"Dx", Dx}}),
      [&](C l) { return l * l * l * (l + wn) + wn * g * E(l) * (Dx * l + Px); }, 1.0);
  // Acceleration control already integrates: the servo does not apply.
  const auto accel = characteristic(*p, Actuation::Acceleration, servo);
  EXPECT_EQ(accel.P0.degree(), 4);
  expectProportional(
      accel, gainsOf(*p, Actuation::Acceleration, {{"Px", Px}, {"Dx", Dx}}),
      [&](C l) { return std::pow(l, 4) + g * E(l) * (Dx * l + Px); }, 1.0);
}

// Model 1.4.2: the D-curves of paper 000 eq. 19-21 must be roots of our function at
// lambda = i omega (they are where a root crosses the imaginary axis).
TEST(Characteristic, Model142DCurvesOfEquations19To21AreRoots) {
  const auto p = makePlant(PlantKind::BallBeam);
  const auto ch = characteristic(*p, Actuation::Effort);
  const double m2 = 1.0, theta1 = 2.0 / 3.0, Ppsi = 12.0, Dpsi = 2.5;
  for (double w : {0.5, 1.3, 4.0, 9.7}) {
    const double Px =
        std::cos(w * tau) / g * (theta1 * std::pow(w, 4) - m2 * g * g) - Ppsi * w * w / g;
    const double Dx =
        std::sin(w * tau) / (g * w) * (theta1 * std::pow(w, 4) - m2 * g * g) - Dpsi * w * w / g;
    const Gains k =
        gainsOf(*p, Actuation::Effort, {{"Px", Px}, {"Dx", Dx}, {"Ppsi", Ppsi}, {"Dpsi", Dpsi}});
    const C lam(0.0, w);
    EXPECT_NEAR(std::abs(ch(lam, k, E(lam))), 0.0, 1e-9 * (1 + std::pow(w, 4))) << "omega " << w;
  }
  // Eq. 19: omega = 0 at Px = -g m2, any Dx.
  const Gains k0 = gainsOf(*p, Actuation::Effort, {{"Px", -g * m2}, {"Dx", 3.0}, {"Ppsi", 1.0}});
  EXPECT_NEAR(std::abs(ch(C(0, 0), k0, 1.0)), 0.0, 1e-12);
}

// Model 2 (pendulum-cart-beam) at paper 000's parameters (sec. 4.1): eq. 22's coefficients
// a, b and one gain set. Our function is the paper's times the determinant of the free
// block's mass matrix, (m2 + m3) J3 - c^2.
namespace model2 {
constexpr double m2 = 1.0, m3 = 0.1, l3 = 1.0;
constexpr double a = 3 * m3 * g / (m3 + 4 * m2), b = 6 * g * (m2 + m3) / (l3 * (m3 + 4 * m2));
constexpr double Px = 0.4, Dx = 0.2, Pp = 1.1, Dp = 0.35;
constexpr double c = m3 * l3 / 2, J3 = m3 * l3 * l3 / 3;
constexpr double scale = (m2 + m3) * J3 - c * c;

void expectEquation(Actuation act, const std::function<C(C)>& paper, DelayType type) {
  const auto p = makePlant(PlantKind::PendulumCartBeam);
  const auto ch = characteristic(*p, act);
  const Gains k = gainsOf(*p, act, {{"Px", Px}, {"Dx", Dx}, {"Pphi", Pp}, {"Dphi", Dp}});
  expectProportional(ch, k, paper, scale);
  EXPECT_EQ(ch.type(k), type);
}
}  // namespace model2

// Paper 000 eq. 25 (model 2.1.2), with eq. 22's second line read as phi-dd = b phi - psi-dd.
TEST(Characteristic, Model212IsEquation25) {
  using namespace model2;
  expectEquation(
      Actuation::Position,
      [](C l) {
        const C e = E(l);
        return Dp * std::pow(l, 5) * e + (Pp * e + 1.0) * std::pow(l, 4) +
               (a + g) * Dx * std::pow(l, 3) * e + ((a + g) * Px * e - b) * l * l -
               b * g * Dx * l * e - b * g * Px * e;
      },
      DelayType::Advanced);
}

// Paper 000 eq. 29 (model 2.2.2): a neutral equation.
TEST(Characteristic, Model222IsEquation29) {
  using namespace model2;
  expectEquation(
      Actuation::Velocity,
      [](C l) {
        const C e = E(l);
        return (1.0 + Dp * e) * std::pow(l, 5) + Pp * std::pow(l, 4) * e - b * std::pow(l, 3) +
               ((a + g) * l * l - b * g) * (Px + l * Dx) * e;
      },
      DelayType::Neutral);
}

// Paper 001 eq. 3.5 (stick, discrete delay): x drifts uncontrolled (lambda^2 divides out).
TEST(Characteristic, StickIsEquation3_5AfterEliminatingTheBase) {
  const auto p = makePlant(PlantKind::StickCart);
  const double m = 0.1, l = 0.3, P = 1.2, D = 0.11;
  const auto full = characteristic(*p, Actuation::Effort);
  const auto ch = full.reduced({"P", "D"});
  EXPECT_EQ(ch.removed_zero_roots, 2);
  const Gains k = gainsOf(*p, Actuation::Effort, {{"P", P}, {"D", D}});
  expectProportional(
      ch, k, [&](C lam) { return lam * lam - 6 * g / l + 6 / (m * l) * (D * lam + P) * E(lam); },
      m * m * l * l / 12);
  EXPECT_EQ(ch.type(k), DelayType::Retarded);
}

// Paper 001 eq. 3.9: with w_2, E = (1 + lambda tau/2)^-3, and multiplying by
// (lambda + 2/tau)^3 (the paper says "by lambda^3", which would not clear the denominators)
// gives a degree-5 polynomial. Expanding the product ourselves:
//   lambda^5 + 6/tau lambda^4 + (12/tau^2 - 6g/l) lambda^3 + (8/tau^3 - 36 g/(l tau)) lambda^2
//   + 48/(m l tau^3) (D - 3/2 m g tau) lambda + 48/(m l tau^3) (P - m g).
// The printed lambda^2 coefficient 12g/(l tau^3) (2l/(3g) - tau^2) = 8/tau^3 - 12 g/(l tau)
// is wrong: the product gives -36 g/(l tau). The other four coefficients agree.
TEST(Characteristic, StickGammaKernelPolynomialCorrectsEquation3_9) {
  const auto p = makePlant(PlantKind::StickCart);
  const double m = 0.1, l = 0.3, P = 1.2, D = 0.11, t = 0.05;
  const auto ch = characteristic(*p, Actuation::Effort).reduced({"P", "D"});
  const Gains k = gainsOf(*p, Actuation::Effort, {{"P", P}, {"D", D}});
  // Our polynomial: (lambda + 2/t)^3 * Delta / (m^2 l^2 / 12), expanded numerically.
  const Polynomial cube = Polynomial{2 / t, 1.0} * Polynomial{2 / t, 1.0} * Polynomial{2 / t, 1.0};
  const Polynomial ours =
      (ch.P0 * cube + ch.delayedPolynomial(k) * (8 / (t * t * t))) * (12 / (m * m * l * l));
  const auto want = stickGammaTwoCoefficients(m, l, P, D, t, g);
  for (int j = 0; j < 6; ++j)
    EXPECT_NEAR(ours[j], want[j], 1e-9 * std::abs(want[j])) << "lambda^" << j;
  const double printed_a2 = 12 * g / (l * t * t * t) * (2 * l / (3 * g) - t * t);
  EXPECT_GT(std::abs(ours[2] - printed_a2), 1e3);  // the paper's slip is not a rounding issue
  // The printed lambda^3 coefficient, 6g/(l tau^2) (2 l/g - tau^2), is right.
  EXPECT_NEAR(ours[3], 6 * g / (l * t * t) * (2 * l / g - t * t), 1e-9 * ours[3]);
}

// Paper 003 eq. 12 in the scaled gains: alpha^2 dpsi k E + lambda (pphi E - alpha^2) +
// lambda^2 E (dphi - dpsi k) + lambda^3. The wheel's angle is not fed back, so lambda
// divides out (its angle drifts).
TEST(Characteristic, ReactionWheelIsEquation12) {
  const auto p = makePlant(PlantKind::ReactionWheel);
  const auto& rw = static_cast<const ReactionWheelPendulum&>(*p);
  const double a2 = rw.alpha2(), k = rw.k(), pp = 79.3, dp = 12.96, dpsi = 0.2;
  const auto ch = characteristic(*p, Actuation::Effort).reduced({"Pphi", "Dphi", "Dpsi"});
  EXPECT_EQ(ch.removed_zero_roots, 1);
  const Gains gains = gainsOf(*p, Actuation::Effort, {{"pphi", pp}, {"dphi", dp}, {"dpsi", dpsi}});
  expectProportional(
      ch, gains,
      [&](C l) {
        const C e = E(l);
        return a2 * dpsi * k * e + l * (pp * e - a2) + l * l * e * (dp - dpsi * k) + l * l * l;
      },
      rw.bodyInertia() * rw.parameters().J_d);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::sim
