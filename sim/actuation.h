#pragma once
// The subject's manipulated variable (paper 000 sec. 2): the see-saw's angle, angular
// velocity, angular acceleration, or a torque on it. For the stick of paper 001 the same
// four schemes act on the base: position, velocity, acceleration, or a horizontal force.
//
// Under the three kinematic schemes the driven coordinate (psi, or the base's x) follows
// the manipulated variable; under Effort the driven coordinate is free and the torque or
// force enters the equations of motion.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/plant.h"

namespace balance::sim {

enum class Actuation { Position, Velocity, Acceleration, Effort };

// 0, 1, 2 for the kinematic schemes (the derivative of the driven coordinate that equals
// the manipulated variable), -1 for Effort.
int kinematicOrder(Actuation a);

// The scheme's name for this plant: "angle"/"position", "velocity", "acceleration",
// "torque"/"force".
std::string_view actuationName(PlantKind plant, Actuation a);

// Schemes the plant supports, in paper order (1..4).
std::vector<Actuation> supportedActuations(PlantKind plant);

// Parses a scheme name for this plant. Throws SpecError naming the accepted names.
Actuation parseActuation(PlantKind plant, std::string_view name);

// Unit of the manipulated variable ("rad", "rad/s", "N m", ...).
std::string manipulatedUnit(PlantKind plant, Actuation a);

}  // namespace balance::sim
