#include "sim/model_code.h"

#include "sim/spec_error.h"

namespace balance::sim {

namespace {
// Paper 000's schemes 1-4, in the order of the code's middle digit.
constexpr Actuation kSchemes[] = {Actuation::Position, Actuation::Velocity, Actuation::Acceleration,
                                  Actuation::Effort};
}  // namespace

ModelCode parseModelCode(std::string_view code) {
  const auto bad = [&] {
    return SpecError("unknown model code '" + std::string(code) +
                     "'; accepted: P.S.C with P = 1 (ball-beam) or 2 (pendulum-cart-beam), S = 1 "
                     "(angle), 2 (velocity), 3 (acceleration) or 4 (torque), C = 1 (no delay) "
                     "or 2 (delayed), e.g. 1.4.2");
  };
  if (code.size() != 5 || code[1] != '.' || code[3] != '.') throw bad();
  const char p = code[0], s = code[2], c = code[4];
  if ((p != '1' && p != '2') || s < '1' || s > '4' || (c != '1' && c != '2')) throw bad();
  ModelCode m{};
  m.plant = p == '1' ? PlantKind::BallBeam : PlantKind::PendulumCartBeam;
  m.actuation = kSchemes[s - '1'];
  m.delayed = c == '2';
  return m;
}

std::string formatModelCode(const ModelCode& m) {
  std::string s = m.plant == PlantKind::BallBeam ? "1." : "2.";
  for (int i = 0; i < 4; ++i) {
    if (kSchemes[i] == m.actuation) s += static_cast<char>('1' + i);
  }
  s += m.delayed ? ".2" : ".1";
  return s;
}

}  // namespace balance::sim
