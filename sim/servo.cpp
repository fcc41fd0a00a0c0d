#include "sim/servo.h"

#include <cmath>
#include <cstdio>

#include "sim/enum_names.h"
#include "sim/spec_error.h"

namespace balance::sim {

namespace {
constexpr std::string_view kNames[] = {"hand", "ideal"};
}  // namespace

bool servoActs(const ServoSpec& s, Actuation a) {
  const int r = kinematicOrder(a);
  return s.kind == ServoKind::Hand && (r == 0 || r == 1);
}

double servoAcceleration(const ServoSpec& s, int order, double mv, double c, double c_dot) {
  if (order == 0) return s.wn * s.wn * (mv - c) - 2.0 * s.wn * c_dot;
  return s.wn * (mv - c_dot);
}

std::string_view servoName(ServoKind k) {
  return enumName(k, kNames);
}

ServoKind parseServo(std::string_view name) {
  if (name == kNames[0]) return ServoKind::Hand;
  if (name == kNames[1]) return ServoKind::Ideal;
  throw SpecError("unknown servo '" + std::string(name) +
                  "'; accepted: hand (the see-saw follows through a servo of bandwidth wn), "
                  "ideal (the papers' schemes)");
}

void checkServo(const ServoSpec& s, Actuation a, double dt) {
  if (!servoActs(s, a)) return;
  if (!std::isfinite(s.wn) || s.wn <= 0.0) {
    throw SpecError("servo wn must be a finite number > 0 rad/s");
  }
  if (s.wn * dt > 2.0) {
    char b[200];
    std::snprintf(b, sizeof b,
                  "servo wn = %g rad/s is too fast for the physics step dt = %g s (wn dt = %g): "
                  "give wn <= %g rad/s or a smaller dt",
                  s.wn, dt, s.wn * dt, 2.0 / dt);
    throw SpecError(b);
  }
}

}  // namespace balance::sim
