#pragma once
// One gain as an axis of a chart or a D-curve: which coordinate, P or D, and the unit it is
// written in (a scaled gain such as paper 003's p_phi is the physical gain divided by
// `scale`, sim/gains.h).

#include <string>

#include "sim/gains.h"

namespace balance::sim {

struct GainAxis {
  std::string name;  // as written: "Px", "pphi"
  int coordinate = 0;
  int order = 0;       // 0 P, 1 D
  double scale = 1.0;  // physical gain = scale * value
};

// The axis for a gain name of this plant and scheme. Throws SpecError for an unknown name.
GainAxis gainAxis(const Plant& plant, Actuation a, const std::string& name);

// The physical gain the axis stands for.
inline double& gainRef(Gains& g, const GainAxis& ax) {
  return (ax.order == 0 ? g.P : g.D)[ax.coordinate];
}
inline double gainValue(const Gains& g, const GainAxis& ax) {
  return (ax.order == 0 ? g.P : g.D)[ax.coordinate];
}

// The primary gain name (the Characteristic term's) of the axis' coordinate and order.
std::string primaryGainName(const Plant& plant, Actuation a, const GainAxis& ax);

}  // namespace balance::sim
