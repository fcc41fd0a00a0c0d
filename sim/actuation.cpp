#include "sim/actuation.h"

#include "sim/spec_error.h"

namespace balance::sim {

namespace {
bool drivesAngle(PlantKind p) {
  return p != PlantKind::StickCart;
}
}  // namespace

int kinematicOrder(Actuation a) {
  switch (a) {
    case Actuation::Position:
      return 0;
    case Actuation::Velocity:
      return 1;
    case Actuation::Acceleration:
      return 2;
    case Actuation::Effort:
      return -1;
  }
  return -1;
}

std::string_view actuationName(PlantKind plant, Actuation a) {
  switch (a) {
    case Actuation::Position:
      return drivesAngle(plant) ? "angle" : "position";
    case Actuation::Velocity:
      return "velocity";
    case Actuation::Acceleration:
      return "acceleration";
    case Actuation::Effort:
      return drivesAngle(plant) ? "torque" : "force";
  }
  return "?";
}

std::vector<Actuation> supportedActuations(PlantKind plant) {
  if (plant == PlantKind::ReactionWheel) return {Actuation::Effort};
  return {Actuation::Position, Actuation::Velocity, Actuation::Acceleration, Actuation::Effort};
}

Actuation parseActuation(PlantKind plant, std::string_view name) {
  std::string accepted;
  for (Actuation a : supportedActuations(plant)) {
    if (actuationName(plant, a) == name) return a;
    if (!accepted.empty()) accepted += ", ";
    accepted += actuationName(plant, a);
  }
  throw SpecError("unknown actuation '" + std::string(name) +
                  "' for this plant; accepted: " + accepted);
}

std::string manipulatedUnit(PlantKind plant, Actuation a) {
  const std::string base = drivesAngle(plant) ? "rad" : "m";
  switch (a) {
    case Actuation::Position:
      return base;
    case Actuation::Velocity:
      return base + "/s";
    case Actuation::Acceleration:
      return base + "/s^2";
    case Actuation::Effort:
      return drivesAngle(plant) ? "N m" : "N";
  }
  return "?";
}

}  // namespace balance::sim
