#pragma once
// Proportions of the reaction-wheel pendulum scene (ui/scenes/reaction_wheel_scene.cpp).

#include "ui/draw_list.h"

namespace balance::ui {

struct ReactionWheelGeometry {
  ReactionWheelGeometry(double l, double J_d, double m_d);

  double l;             // m, pivot to axle
  double wheel_radius;  // m, sqrt(J_d / m_d): a ring with the wheel's mass and inertia
  double rim_width;     // m
  double body_width;    // m
  double stand_height;  // m

  Vec2 axle(double phi) const;                // m
  Vec2 marker(double phi, double psi) const;  // m, the rim marker's centre
};

}  // namespace balance::ui
