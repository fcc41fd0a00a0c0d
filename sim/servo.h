#pragma once
// How the driven coordinate (the see-saw's psi, the stick's base x) follows the manipulated
// variable under the angle/position and velocity schemes (issue 18).
//
// The papers' schemes are ideal: c = mv (angle) or c' = mv (velocity) at every instant. A
// device does not report continuously (a gamepad every 4-8 ms, a mouse every 1-8 ms), so a
// smooth hand motion arrives as steps, and an ideal angle scheme turns each step into a burst
// of rotation within one physics step (psi' of step / dt: 8 times the hand's speed at 8 ms
// reports), an impulse on everything coupled to psi'. A see-saw moved by a hand has inertia:
// the force on it, so the driven coordinate's acceleration, stays finite. The smallest
// realization with a finite acceleration is
//
//   angle (r = 0):     c'' = wn^2 (mv - c) - 2 wn c'   a critically damped second-order
//                      servo: c / mv = wn^2 / (s + wn)^2, no overshoot, lag 2 / wn;
//   velocity (r = 1):  c'' = wn (mv - c')              a first-order velocity loop:
//                      c' / mv = wn / (s + wn), lag 1 / wn;
//   acceleration (r = 2): c'' = mv as before (it already integrates: no servo).
//
// A first-order position loop (c' = wn (mv - c)) would still jump c' at every report (an
// impulse), and a second-order velocity loop adds lag that a finite force does not need.
// The default, "hand", has wn = kHandServoWn = 100 rad/s: -3 dB at 0.644 wn = 10.2 Hz, the
// fastest a hand moves (physiological tremor, 8-12 Hz; voluntary tracking stays below 5 Hz,
// where the angle servo passes 91 % of the amplitude). Its lag, 2 / wn = 20 ms under angle
// control, is the same for every device; the report interval T adds a mean latency of T / 2
// (0.5-4 ms for 1-8 ms reports), and the servo passes a report rate's ripple reduced by
// (wn / omega_r)^2 = 1.6 % at 125 Hz (omega_r = 2 pi / T). docs/models.md has the measured
// numbers. "ideal" keeps the papers' schemes.

#include <string>
#include <string_view>

#include "sim/actuation.h"

namespace balance::sim {

enum class ServoKind { Hand, Ideal };

inline constexpr double kHandServoWn = 100.0;  // rad/s, see above

struct ServoSpec {
  ServoKind kind = ServoKind::Hand;
  double wn = kHandServoWn;  // rad/s, the servo's natural frequency (the velocity loop's 1/T)
};

// Whether the servo acts: kind Hand under the angle/position or velocity scheme.
bool servoActs(const ServoSpec& s, Actuation a);

// The driven coordinate's acceleration c'' under the servo for kinematic order r (0 or 1),
// given the manipulated variable and the driven coordinate's position c and velocity c_dot.
double servoAcceleration(const ServoSpec& s, int order, double mv, double c, double c_dot);

// "hand" or "ideal".
std::string_view servoName(ServoKind k);
// Throws SpecError naming the accepted names.
ServoKind parseServo(std::string_view name);

// Throws SpecError unless wn is finite and > 0 and, with the physics step dt, wn dt <= 2 (the
// explicit RK4 step resolves the servo: stable to 2.78, accurate well below).
void checkServo(const ServoSpec& s, Actuation a, double dt);

}  // namespace balance::sim
