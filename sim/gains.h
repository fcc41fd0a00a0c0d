#pragma once
// The delayed PD law's gains, under the papers' names and signs, so a gain set copied from
// a paper means the same here. The law is
//   mv = sum_i P_i q_i(t - tau) + D_i qdot_i(t - tau)
// with mv the manipulated variable (paper 000 eq. 17-18, 23-24, 27-28, 34-35; paper 001
// eq. 2.2; paper 003 eq. 3-4, 21). Under a kinematic scheme the driven coordinate carries no
// gain (paper 000 eq. 23: psi is set, not fed back); under torque or force every coordinate
// may.
//
// Names: "P" + coordinate and "D" + coordinate (Px, Dx, Ppsi, Dpsi, Pphi, Dphi). Aliases:
// the stick's angle gains are P and D as in paper 001; the reaction wheel's also go by the
// scaled names of paper 003 eq. 6-7 (pphi, dphi, ppsi, dpsi: divided by l^2 m_d + J_A).

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "sim/actuation.h"
#include "sim/plant.h"

namespace balance::sim {

struct Gains {
  std::array<double, kMaxDof> P{};  // per coordinate, mv unit / coordinate unit
  std::array<double, kMaxDof> D{};  // per coordinate, mv unit s / coordinate unit
};

struct GainInfo {
  std::string name;  // as written in gain lists: "Px"
  int coordinate;    // index into q
  int order;         // 0 proportional (P), 1 derivative (D)
  double scale;      // physical gain = scale * value (1, or l^2 m_d + J_A for scaled names)
  std::string unit;  // of the value as written
  bool alias;        // another name of a gain listed before it
};

// Every name accepted for this plant and scheme, primary names first.
std::vector<GainInfo> gainTable(const Plant& plant, Actuation a);

// The entry of `table` (gainTable's) named `name`. Throws SpecError naming the accepted names.
const GainInfo& gainNamed(const std::vector<GainInfo>& table, std::string_view name);

// Parses name = value pairs into Gains. Throws SpecError for a name the model lacks (with the
// accepted names), a non-finite value, or one gain given twice under two names.
Gains makeGains(const Plant& plant, Actuation a,
                const std::vector<std::pair<std::string, double>>& values);

// The primary name = value pairs of g (for logs and JSON).
std::vector<std::pair<std::string, double>> listGains(const Plant& plant, Actuation a,
                                                      const Gains& g);

}  // namespace balance::sim
