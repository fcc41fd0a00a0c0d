#include "sim/plant_registry.h"

#include <array>
#include <cmath>

#include "sim/ball_beam.h"
#include "sim/enum_names.h"
#include "sim/pendulum_cart_beam.h"
#include "sim/reaction_wheel_pendulum.h"
#include "sim/spec_error.h"
#include "sim/stick_cart.h"

namespace balance::sim {

namespace {

constexpr std::array<PlantKind, 4> kPlants{PlantKind::BallBeam, PlantKind::PendulumCartBeam,
                                           PlantKind::StickCart, PlantKind::ReactionWheel};

// The overrides into p, each checked against the plant's table (sim/param_fields.h).
template <typename P>
void apply(P& p, std::span<const ParamField<P>> fields, const ParamOverrides& overrides,
           std::string_view plant) {
  for (const auto& [name, value] : overrides) {
    const ParamField<P>* f = nullptr;
    for (const auto& candidate : fields) {
      if (candidate.name == name) f = &candidate;
    }
    if (f == nullptr) {
      std::string accepted;
      for (const auto& c : fields) accepted += (accepted.empty() ? "" : ", ") + std::string(c.name);
      throw SpecError("unknown parameter '" + name + "' for plant " + std::string(plant) +
                      "; accepted: " + accepted);
    }
    if (!std::isfinite(value) || (f->positive ? value <= 0.0 : value < 0.0)) {
      throw SpecError("parameter " + name + " = " + std::to_string(value) +
                      " is out of range; it must be " + (f->positive ? "> 0" : ">= 0"));
    }
    p.*(f->member) = value;
  }
}

// The plant's default parameters with the overrides applied.
template <typename PlantType>
typename PlantType::Params withOverrides(const ParamOverrides& o, std::string_view plant) {
  typename PlantType::Params p;
  apply(p, PlantType::paramFields(), o, plant);
  return p;
}

bool overridden(const ParamOverrides& o, std::string_view name) {
  for (const auto& kv : o) {
    if (kv.first == name) return true;
  }
  return false;
}

}  // namespace

std::string_view plantName(PlantKind kind) {
  static constexpr std::string_view kNames[] = {"ball-beam", "pendulum-cart-beam", "stick-cart",
                                                "reaction-wheel"};
  return std::string_view(enumName(kind, kNames));
}

std::span<const PlantKind> allPlants() {
  return kPlants;
}

PlantKind parsePlantName(std::string_view name) {
  std::string accepted;
  for (PlantKind k : kPlants) {
    if (plantName(k) == name) return k;
    accepted += (accepted.empty() ? "" : ", ") + std::string(plantName(k));
  }
  throw SpecError("unknown plant '" + std::string(name) + "'; accepted: " + accepted);
}

std::shared_ptr<const Plant> makePlant(PlantKind kind, const ParamOverrides& o) {
  const std::string_view name = plantName(kind);
  switch (kind) {
    case PlantKind::BallBeam: {
      auto p = withOverrides<BallBeam>(o, name);
      if (overridden(o, "l1") && !overridden(o, "x_max")) p.x_max = p.l1 / 2;
      return std::make_shared<BallBeam>(p);
    }
    case PlantKind::PendulumCartBeam: {
      auto p = withOverrides<PendulumCartBeam>(o, name);
      if (overridden(o, "l1") && !overridden(o, "x_max")) p.x_max = p.l1 / 2;
      return std::make_shared<PendulumCartBeam>(p);
    }
    case PlantKind::StickCart:
      return std::make_shared<StickCart>(withOverrides<StickCart>(o, name));
    case PlantKind::ReactionWheel:
      return std::make_shared<ReactionWheelPendulum>(withOverrides<ReactionWheelPendulum>(o, name));
  }
  throw SpecError("unknown plant kind");
}

}  // namespace balance::sim
