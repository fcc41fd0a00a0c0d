#pragma once
// Plants by name ("ball-beam", "pendulum-cart-beam", "stick-cart", "reaction-wheel") and
// their construction from the papers' defaults plus named parameter overrides.

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sim/plant.h"

namespace balance::sim {

using ParamOverrides = std::vector<std::pair<std::string, double>>;

std::string_view plantName(PlantKind kind);
std::span<const PlantKind> allPlants();
// Throws SpecError naming the accepted plant names.
PlantKind parsePlantName(std::string_view name);

// The plant with the paper's parameters, then each override applied in order. Throws
// SpecError for an unknown name (listing the plant's parameters) or an invalid value.
// Where a failure limit derives from a geometric parameter (x_max = l1/2) and only the
// latter is overridden, the limit follows it.
std::shared_ptr<const Plant> makePlant(PlantKind kind, const ParamOverrides& overrides = {});

}  // namespace balance::sim
