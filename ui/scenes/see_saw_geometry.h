#pragma once
// The see-saw drawn by both of paper 000's scenes (ui/scenes/see_saw_scene.cpp), with its
// proportions public so tests can compute where a body must appear.

#include <optional>

#include "ui/draw_list.h"
#include "ui/scene.h"

namespace balance::ui {

struct SeeSawGeometry {
  SeeSawGeometry(double l1, double psi_max);

  double l1;              // m, beam length (pivot at its centre)
  double thickness;       // m, beam thickness (drawn centred on the model's beam line)
  double ball_radius;     // m
  double cart_width;      // m
  double cart_height;     // m
  double support_height;  // m, pivot above the ground
  double psi_limit;       // rad, largest beam angle the layout makes room for

  // The point at distance x along the beam (angle psi) lifted `height` above its top surface.
  Vec2 onTop(double x, double psi, double height) const;
  // Ground, support, beam, the target band on the beam, the pivot.
  void drawBeam(double psi, const std::optional<TargetZone>& target, DrawList& out) const;
  // Highest point of the beam's top surface at the stop (m).
  double topOfBeamReach() const;
};

}  // namespace balance::ui
