// makePlantScene: the scene for each plant kind.

#include <stdexcept>

#include "sim/ball_beam.h"
#include "sim/pendulum_cart_beam.h"
#include "sim/reaction_wheel_pendulum.h"
#include "sim/stick_cart.h"
#include "ui/scene.h"

namespace balance::ui {

std::unique_ptr<PlantScene> makeBallBeamScene(const sim::BallBeam& p);
std::unique_ptr<PlantScene> makePendulumCartBeamScene(const sim::PendulumCartBeam& p);
std::unique_ptr<PlantScene> makeStickCartScene(const sim::StickCart& p);
std::unique_ptr<PlantScene> makeReactionWheelScene(const sim::ReactionWheelPendulum& p);

std::unique_ptr<PlantScene> makePlantScene(const sim::Plant& plant) {
  switch (plant.kind()) {
    case sim::PlantKind::BallBeam:
      return makeBallBeamScene(dynamic_cast<const sim::BallBeam&>(plant));
    case sim::PlantKind::PendulumCartBeam:
      return makePendulumCartBeamScene(dynamic_cast<const sim::PendulumCartBeam&>(plant));
    case sim::PlantKind::StickCart:
      return makeStickCartScene(dynamic_cast<const sim::StickCart&>(plant));
    case sim::PlantKind::ReactionWheel:
      return makeReactionWheelScene(dynamic_cast<const sim::ReactionWheelPendulum&>(plant));
  }
  throw std::logic_error("makePlantScene: unknown plant kind");
}

}  // namespace balance::ui
