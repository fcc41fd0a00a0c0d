#pragma once
// First-order (state-space) form of a linearized plant under an actuation scheme, built from
// Plant::linearization() (M0 qddot + S0 q = b effort), the scheme's kinematic order r and
// the driven coordinate c (sim/actuation.h):
//
//   x' = A x + B u   while the manipulated variable u is held,
//   x -> x + J (u_new - u_old)   when a held u jumps (sampled-data control).
//
// effort (torque/force): x = (q, qdot),          qddot = M0^-1 (b u - S0 q).
// acceleration (r = 2):  x = (q, qdot),          c'' = u,
//                        q_f'' = -M_ff^-1 (S_f. q + M_fc u)          (f: the free coordinates).
// velocity (r = 1):      x = (q, qdot_f),        c' = u, q_f'' = -M_ff^-1 S_f. q;
//                        a jump of u (the driven velocity) is an impulse on the free ones:
//                        J: qdot_f += -M_ff^-1 M_fc du (as the simulator does, sim/simulation.h).
// angle/position (r = 0): x = (q_f, qdot_f),     c = u, q_f'' = -M_ff^-1 (S_ff q_f + S_fc u);
//                        a jump of c moves the free coordinates: J: q_f += -M_ff^-1 M_fc du.
// With the hand's servo under angle or velocity control (sim/servo.h) the driven coordinate
// is a state again, x = (q, qdot) as under acceleration, with its acceleration from the servo:
//   angle:    c'' = wn^2 (u - c) - 2 wn c',     velocity: c'' = wn (u - c'),
//   q_f'' = -M_ff^-1 (S_f. q + M_fc c'');       no jump (J = 0).
// Where M_fc != 0 (the pendulum-cart) the analogue loop under r = 0, 1 feeds back derivatives
// of the delayed state (neutral/advanced, paper 000 eq. 25, 29) and has no such form; the
// sampled-data loop does, through J.
//
// The PD law u = K x (sim/gains.h) reads the plant's coordinates and velocities.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/actuation.h"
#include "sim/gains.h"
#include "sim/plant.h"
#include "sim/servo.h"

namespace balance::sim {

struct StateSpace {
  Eigen::MatrixXd A;
  Eigen::VectorXd B;
  Eigen::VectorXd J;             // jump per unit change of the held u (zero if none)
  std::vector<int> plant_state;  // plant State index ([q, qdot]) of each component
  int driven = -1;               // driven coordinate under a kinematic scheme, else -1
  int order = -1;                // kinematic order r, -1 for effort
  bool servo = false;            // the driven coordinate follows u through the servo

  int size() const { return static_cast<int>(A.rows()); }
  bool jumps() const { return J.size() > 0 && J.lpNorm<Eigen::Infinity>() > 0.0; }
};

// `servo` applies under angle and velocity control only; the default is the papers' ideal
// schemes.
StateSpace stateSpace(const Plant& plant, Actuation a,
                      const ServoSpec& servo = ServoSpec{ServoKind::Ideal, kHandServoWn});

// The PD law's row K (u = K x) for these gains. A gain on a quantity that is not a state
// component (the driven coordinate under a kinematic scheme) is a SpecError.
Eigen::RowVectorXd feedbackRow(const StateSpace& ss, const Plant& plant, const Gains& g);

// The plant State ([q, qdot]) for a state-space vector and the held u (the driven
// coordinate's position or velocity comes from u where it is not a state component).
State plantStateOf(const StateSpace& ss, const Plant& plant, const Eigen::VectorXd& x, double u);

// Drops the components that nothing reads: a component whose column in A is zero and whose
// entry in K is zero only integrates (the drifting base of the stick, the reaction wheel's
// angle); its own eigenvalue is 0 (multiplier 1 when sampled). Repeats until none is left.
// Returns the number dropped; ss and K are reduced in place.
int dropUnobserved(StateSpace& ss, Eigen::RowVectorXd& K);

// Rank of Kalman's controllability matrix [b, Ab, ..., A^(n-1) b] (columns scaled to unit
// norm, singular values below 1e-9 of the largest count as zero), b = B + A J: with a jump
// term the input acts through its derivative, x' = A x + B u + J u', and x - J u obeys
// (x - J u)' = A (x - J u) + (B + A J) u.
int controllabilityRank(const StateSpace& ss);

}  // namespace balance::sim
