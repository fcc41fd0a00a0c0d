#pragma once
// Paper 000's model codes: "1.4.2" = model 1 (ball and beam), scheme 4 (torque), case 2
// (with feedback delay). 2 plants x 4 schemes x 2 cases = 16 models.
//   plant:  1 ball-beam, 2 pendulum-cart-beam
//   scheme: 1 angle, 2 angular velocity, 3 angular acceleration, 4 torque
//   case:   1 real-time feedback (tau = 0), 2 delayed feedback (tau > 0)

#include <string>
#include <string_view>

#include "sim/actuation.h"
#include "sim/plant.h"

namespace balance::sim {

struct ModelCode {
  PlantKind plant;
  Actuation actuation;
  bool delayed;
};

// Throws SpecError for anything but the 16 codes.
ModelCode parseModelCode(std::string_view code);
std::string formatModelCode(const ModelCode& m);

}  // namespace balance::sim
