#include "app/catalog.h"

#include <sstream>

#include "sim/actuation.h"
#include "sim/gains.h"
#include "sim/plant_registry.h"

namespace balance::app {

std::string modelCatalog() {
  std::ostringstream o;
  o << "Plants, their parameters (default, unit), actuation schemes and gains:\n";
  for (sim::PlantKind kind : sim::allPlants()) {
    const auto plant = sim::makePlant(kind);
    o << "\n  " << sim::plantName(kind) << "\n    state:";
    for (int i = 0; i < plant->stateSize(); ++i) {
      o << ' ' << plant->stateName(i) << " [" << plant->stateUnit(i) << "]";
    }
    o << "\n    --param:";
    for (const auto& p : plant->params())
      o << ' ' << p.name << '=' << p.value << " [" << p.unit << "]";
    o << '\n';
    for (sim::Actuation a : sim::supportedActuations(kind)) {
      o << "    --actuation " << sim::actuationName(kind, a) << " (mv in "
        << sim::manipulatedUnit(kind, a) << "), gains:";
      for (const auto& g : sim::gainTable(*plant, a)) {
        o << ' ' << g.name << " [" << g.unit << "]";
      }
      o << '\n';
    }
  }
  o << "\nModel codes of paper 000 (--model P.S.C): P 1 ball-beam, 2 pendulum-cart-beam; S 1 angle,"
       " 2 velocity,\n3 acceleration, 4 torque; C 1 no delay, 2 delayed. Example: 1.4.2.\n";
  return o.str();
}

}  // namespace balance::app
