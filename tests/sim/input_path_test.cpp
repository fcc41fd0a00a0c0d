// sim/input_path: gain, dead zone, quantization, saturation, sampling, motor delay.

#include "sim/input_path.h"

#include <gtest/gtest.h>

#include "sim/spec_error.h"

namespace balance::sim {
namespace {
namespace BALANCE_UNITY_ID {

TEST(InputMapping, GainDeadZoneAndClamp) {
  const InputMapping m{2.0, 0.1};
  EXPECT_EQ(mapInput(m, 0.05), 0.0);
  EXPECT_EQ(mapInput(m, -0.1), 0.0);
  EXPECT_DOUBLE_EQ(mapInput(m, 0.55), 2.0 * 0.5);  // (0.55 - 0.1) / 0.9 = 0.5
  EXPECT_DOUBLE_EQ(mapInput(m, -1.0), -2.0);
  EXPECT_DOUBLE_EQ(mapInput(m, 3.0), 2.0);  // a device beyond its range is clamped
}

// Paper 003 eq. 20: Q_quant = Q_qs Int(Q_com / Q_qs), Int rounding toward zero; eq. 19
// (corrected): saturated at Q_max sign(Q_quant).
TEST(QuantizeSaturate, PaperEquations19And20) {
  ActuatorSpec a;
  a.quantum = 0.000537;
  a.saturation = 0.0537;
  EXPECT_DOUBLE_EQ(quantizeSaturate(a, 0.0012), 2 * 0.000537);
  EXPECT_DOUBLE_EQ(quantizeSaturate(a, -0.0012), -2 * 0.000537);  // toward zero, not floor
  EXPECT_EQ(quantizeSaturate(a, 0.0005), 0.0);
  EXPECT_DOUBLE_EQ(quantizeSaturate(a, 0.2), 0.0537);
  EXPECT_DOUBLE_EQ(quantizeSaturate(a, -0.2), -0.0537);
}

TEST(ActuatorPath, ZeroOrderHoldSampling) {
  ActuatorSpec a;
  a.sampling_period = 0.004;
  ActuatorPath p(a, 0.001);
  EXPECT_EQ(p.samplingSteps(), 4);
  const double in[] = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  const double want[] = {1, 1, 1, 1, 5, 5, 5, 5, 9};
  for (int k = 0; k < 9; ++k) EXPECT_EQ(p.apply(k, in[k]), want[k]) << k;
}

TEST(ActuatorPath, MotorDelayInWholeSteps) {
  ActuatorSpec a;
  a.motor_delay = 0.003;
  ActuatorPath p(a, 0.001);
  const double want[] = {0, 0, 0, 10, 11, 12};
  for (int k = 0; k < 6; ++k) EXPECT_EQ(p.apply(k, 10.0 + k), want[k]) << k;
}

TEST(ActuatorPath, RejectsPeriodsThatAreNotWholeSteps) {
  ActuatorSpec a;
  a.sampling_period = 0.0025;
  EXPECT_THROW(ActuatorPath(a, 0.001), SpecError);
  a.sampling_period = 0;
  a.motor_delay = -0.001;
  EXPECT_THROW(ActuatorPath(a, 0.001), SpecError);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::sim
