#include "sim/plant.h"

#include "sim/lagrangian.h"

namespace balance::sim {

double Plant::energy(const State& s) const {
  const int n = dof();
  const DofVec q = s.head(n);
  const DofVec qd = s.tail(n);
  return 0.5 * qd.dot(massMatrix(q) * qd) + potential(q);
}

DofVec Plant::freeForces(const DofVec& q, const DofVec& qdot) const {
  DofMat dM[kMaxDof];
  massMatrixDerivatives(q, dM);
  return -velocityTerms(dM, dof(), qdot) - potentialGradient(q);
}

void Plant::dynamics(const DofVec& q, const DofVec& qdot, DofMat& M, DofVec& F) const {
  M = massMatrix(q);
  F = freeForces(q, qdot);
}

int Plant::coordinateIndex(std::string_view name) const {
  const auto c = coordinates();
  for (int i = 0; i < static_cast<int>(c.size()); ++i) {
    if (c[i].name == name) return i;
  }
  return -1;
}

std::string Plant::stateName(int i) const {
  const auto c = coordinates();
  const int n = dof();
  return i < n ? std::string(c[i].name) : std::string(c[i - n].name) + "_dot";
}

std::string Plant::stateUnit(int i) const {
  const auto c = coordinates();
  const int n = dof();
  return i < n ? std::string(c[i].unit) : std::string(c[i - n].unit) + "/s";
}

int Plant::stateIndex(std::string_view name) const {
  for (int i = 0; i < stateSize(); ++i) {
    if (stateName(i) == name) return i;
  }
  return -1;
}

}  // namespace balance::sim
