#include "sim/gains.h"

#include <cmath>

#include "sim/reaction_wheel_pendulum.h"
#include "sim/spec_error.h"

namespace balance::sim {

namespace {

// mv unit s^k / coordinate unit, written readably: "N m/rad", "rad s/m", "rad/(m s)".
std::string gainUnit(PlantKind plant, Actuation a, std::string_view coord_unit, int order) {
  const bool angle = plant != PlantKind::StickCart;
  std::string num;
  int time_exp = order;  // D gains carry one extra power of s
  switch (a) {
    case Actuation::Position:
      num = angle ? "rad" : "m";
      break;
    case Actuation::Velocity:
      num = angle ? "rad" : "m";
      time_exp -= 1;
      break;
    case Actuation::Acceleration:
      num = angle ? "rad" : "m";
      time_exp -= 2;
      break;
    case Actuation::Effort:
      num = angle ? "N m" : "N";
      break;
  }
  if (time_exp > 0) num += " s";
  std::string den(coord_unit);
  if (time_exp == -1) den += " s";
  if (time_exp == -2) den += " s^2";
  if (time_exp < 0) den = "(" + den + ")";
  return num + "/" + den;
}

}  // namespace

std::vector<GainInfo> gainTable(const Plant& plant, Actuation a) {
  std::vector<GainInfo> t;
  const auto coords = plant.coordinates();
  const int driven = kinematicOrder(a) >= 0 ? plant.drivenCoordinate() : -1;
  for (int order = 0; order < 2; ++order) {
    for (int i = 0; i < plant.dof(); ++i) {
      if (i == driven) continue;
      const std::string name = std::string(order == 0 ? "P" : "D") + std::string(coords[i].name);
      t.push_back({name, i, order, 1.0, gainUnit(plant.kind(), a, coords[i].unit, order), false});
    }
  }
  // Paper 001 calls the stick's angle gains plain P and D: list those first.
  if (plant.kind() == PlantKind::StickCart) {
    const int phi = plant.coordinateIndex("phi");
    std::vector<GainInfo> primary;
    for (int order = 0; order < 2; ++order) {
      primary.push_back({order == 0 ? "P" : "D", phi, order, 1.0,
                         gainUnit(plant.kind(), a, "rad", order), false});
    }
    for (auto& g : t) {
      if (g.coordinate == phi) g.alias = true;
    }
    t.insert(t.begin(), primary.begin(), primary.end());
  }
  // Paper 003 eq. 6-7: scaled gains p_phi = P_phi / (l^2 m_d + J_A), etc.
  if (plant.kind() == PlantKind::ReactionWheel) {
    const double inertia = static_cast<const ReactionWheelPendulum&>(plant).bodyInertia();
    const std::size_t n = t.size();
    for (std::size_t k = 0; k < n; ++k) {
      GainInfo s = t[k];
      s.name[0] = static_cast<char>(s.name[0] == 'P' ? 'p' : 'd');
      s.scale = inertia;
      s.unit = s.order == 0 ? "1/s^2" : "1/s";
      s.alias = true;
      t.push_back(s);
    }
  }
  return t;
}

const GainInfo& gainNamed(const std::vector<GainInfo>& table, std::string_view name) {
  const GainInfo* info = nullptr;
  for (const GainInfo& g : table) {
    if (g.name == name) info = &g;
  }
  if (info != nullptr) return *info;
  std::string accepted;
  for (const GainInfo& g : table) accepted += (accepted.empty() ? "" : ", ") + g.name;
  throw SpecError("unknown gain '" + std::string(name) + "' for this model; accepted: " + accepted);
}

Gains makeGains(const Plant& plant, Actuation a,
                const std::vector<std::pair<std::string, double>>& values) {
  const auto table = gainTable(plant, a);
  Gains g;
  std::array<std::string, 2 * kMaxDof> given_as{};
  for (const auto& [name, value] : values) {
    const GainInfo* info = &gainNamed(table, name);
    if (!std::isfinite(value)) throw SpecError("gain " + name + " is not a finite number");
    std::string& slot = given_as[info->order * kMaxDof + info->coordinate];
    if (!slot.empty()) {
      throw SpecError("gain " + name + " given twice (also as " + slot + ")");
    }
    slot = name;
    (info->order == 0 ? g.P : g.D)[info->coordinate] = info->scale * value;
  }
  return g;
}

std::vector<std::pair<std::string, double>> listGains(const Plant& plant, Actuation a,
                                                      const Gains& g) {
  std::vector<std::pair<std::string, double>> out;
  for (const auto& info : gainTable(plant, a)) {
    if (info.alias) continue;
    out.emplace_back(info.name, (info.order == 0 ? g.P : g.D)[info.coordinate] / info.scale);
  }
  return out;
}

}  // namespace balance::sim
