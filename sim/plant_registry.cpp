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

template <typename P>
struct Field {
  std::string_view name;
  double P::*member;
  bool positive;  // must be > 0 (masses, lengths, limits); otherwise >= 0
};

template <typename P, std::size_t N>
void apply(P& p, const std::array<Field<P>, N>& fields, const ParamOverrides& overrides,
           std::string_view plant) {
  for (const auto& [name, value] : overrides) {
    const Field<P>* f = nullptr;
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
      using P = BallBeam::Params;
      static constexpr std::array<Field<P>, 7> f{{{"m1", &P::m1, true},
                                                  {"l1", &P::l1, true},
                                                  {"m2", &P::m2, true},
                                                  {"rolling", &P::rolling, false},
                                                  {"g", &P::g, true},
                                                  {"x_max", &P::x_max, true},
                                                  {"psi_max", &P::psi_max, true}}};
      P p;
      apply(p, f, o, name);
      if (overridden(o, "l1") && !overridden(o, "x_max")) p.x_max = p.l1 / 2;
      return std::make_shared<BallBeam>(p);
    }
    case PlantKind::PendulumCartBeam: {
      using P = PendulumCartBeam::Params;
      static constexpr std::array<Field<P>, 9> f{{{"m1", &P::m1, true},
                                                  {"l1", &P::l1, true},
                                                  {"m2", &P::m2, true},
                                                  {"m3", &P::m3, true},
                                                  {"l3", &P::l3, true},
                                                  {"g", &P::g, true},
                                                  {"x_max", &P::x_max, true},
                                                  {"psi_max", &P::psi_max, true},
                                                  {"phi_max", &P::phi_max, true}}};
      P p;
      apply(p, f, o, name);
      if (overridden(o, "l1") && !overridden(o, "x_max")) p.x_max = p.l1 / 2;
      return std::make_shared<PendulumCartBeam>(p);
    }
    case PlantKind::StickCart: {
      using P = StickCart::Params;
      static constexpr std::array<Field<P>, 5> f{{{"m", &P::m, true},
                                                  {"l", &P::l, true},
                                                  {"g", &P::g, true},
                                                  {"phi_max", &P::phi_max, true},
                                                  {"x_max", &P::x_max, true}}};
      P p;
      apply(p, f, o, name);
      return std::make_shared<StickCart>(p);
    }
    case PlantKind::ReactionWheel: {
      using P = ReactionWheelPendulum::Params;
      static constexpr std::array<Field<P>, 8> f{{{"l", &P::l, true},
                                                  {"L", &P::L, true},
                                                  {"J_A", &P::J_A, true},
                                                  {"J_d", &P::J_d, true},
                                                  {"m", &P::m, true},
                                                  {"m_d", &P::m_d, true},
                                                  {"g", &P::g, true},
                                                  {"phi_max", &P::phi_max, true}}};
      P p;
      apply(p, f, o, name);
      return std::make_shared<ReactionWheelPendulum>(p);
    }
  }
  throw SpecError("unknown plant kind");
}

}  // namespace balance::sim
